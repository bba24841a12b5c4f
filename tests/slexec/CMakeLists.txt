ribfarm_gtest(slexec_tests
  SOURCES CorpusTest.cpp RuntimeTest.cpp
  LIBS ribfarm_slexec)
