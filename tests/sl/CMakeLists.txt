ribfarm_gtest(sl_tests
  SOURCES NoiseTest.cpp NoiseLanesTest.cpp SplineTest.cpp BuiltinsTest.cpp
  LIBS ribfarm_sl)
