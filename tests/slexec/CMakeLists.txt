ribfarm_gtest(slexec_tests
  SOURCES CorpusTest.cpp
  LIBS ribfarm_slexec)
