# The thesis scene generator, written against ribfarm's RenderMan C API as the thesis's own
# program was written against the RenderMan API (Annex 5).
add_library(ribfarm_thesis_scene STATIC
  Camara.cpp
  City.cpp
  MeshBuilder.cpp
  SkyDome.cpp
  SunPath.cpp
  ThesisScene.cpp
)
target_link_libraries(ribfarm_thesis_scene PUBLIC ribfarm-ri)
ribfarm_warnings(ribfarm_thesis_scene)

add_executable(thesis-scene main.cpp)
target_link_libraries(thesis-scene PRIVATE ribfarm_thesis_scene ribfarm_cli)
ribfarm_warnings(thesis-scene)
