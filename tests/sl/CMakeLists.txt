ribfarm_gtest(sl_tests
  SOURCES NoiseTest.cpp SplineTest.cpp BuiltinsTest.cpp
  LIBS ribfarm_sl)
