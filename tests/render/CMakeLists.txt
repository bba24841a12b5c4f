ribfarm_gtest(render_tests
  SOURCES PixelFilterTest.cpp DepthFilterTest.cpp SamplingTest.cpp RenderTest.cpp MotionBlurTest.cpp GeometryCacheTest.cpp
          RibrenderCommandTest.cpp ShadingReuseTest.cpp SubdivisionSilhouetteTest.cpp TiledTerrainTest.cpp
  LIBS ribfarm_render PkgConfig::OIIO)
# RibrenderCommandTest runs the command.
add_dependencies(render_tests ribrender)
target_compile_definitions(render_tests PRIVATE RIBRENDER_BIN="$<TARGET_FILE:ribrender>")
