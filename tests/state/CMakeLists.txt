ribfarm_gtest(state_tests
  SOURCES
    ArchiveTest.cpp
    ConditionalTest.cpp
    GraphicsStateTest.cpp
    RealRibTest.cpp
    TransformTest.cpp
  LIBS ribfarm_state
  LABELS unit)
