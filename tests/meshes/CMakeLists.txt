include(${PROJECT_SOURCE_DIR}/renderer/geometry/PolygonMeshes.cmake)
ribfarm_gtest(mesh_tests
  SOURCES
    PolygonMeshTest.cpp
    TriangulationTest.cpp
    ${RIBFARM_POLYGON_MESH_SOURCES}
  LIBS ribfarm_state embree
  LABELS unit)
target_include_directories(mesh_tests PRIVATE ${PROJECT_SOURCE_DIR}/renderer/geometry ${PROJECT_SOURCE_DIR}/renderer/core)
