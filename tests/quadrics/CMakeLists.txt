ribfarm_gtest(quadric_tests
  SOURCES
    QuadricIntersectionTest.cpp
    QuadricRootsTest.cpp
    QuadricShadingTest.cpp
  LIBS ribfarm_geometry
  LABELS unit)
