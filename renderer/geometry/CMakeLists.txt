# libribfarm_geometry: RIB primitives as Embree geometry (Shape.h). Each family lists its
# sources in its own file so they can grow independently.
include(Quadrics.cmake)
include(PolygonMeshes.cmake)
add_library(ribfarm_geometry STATIC Shape.cpp MotionSteps.cpp CurveSet.cpp NuPatch.cpp NurbsBasis.cpp TrimRegion.cpp Tessellation.cpp DisplacementGrid.cpp DicedSurface.cpp PatchNet.cpp DicedPolygons.cpp DicedSubdivision.cpp PatchMesh.cpp PointCloud.cpp SubdivisionSurface.cpp DepthMap.cpp BlobbyField.cpp Blobby.cpp BlobbyMotion.cpp ClosedSurface.cpp ${RIBFARM_QUADRIC_SOURCES} ${RIBFARM_POLYGON_MESH_SOURCES})
target_link_libraries(ribfarm_geometry PUBLIC ribfarm_state ribfarm_core embree PRIVATE ribfarm_imageio)
ribfarm_warnings(ribfarm_geometry)
