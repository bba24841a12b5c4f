ribfarm_gtest(mesh_tests
  SOURCES
    PolygonMeshTest.cpp
    TriangulationTest.cpp
    PatchTextureCoordinatesTest.cpp
  LIBS ribfarm_geometry
  LABELS unit)
