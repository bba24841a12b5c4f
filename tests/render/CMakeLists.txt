ribfarm_gtest(render_tests
  SOURCES PixelFilterTest.cpp SamplingTest.cpp RenderTest.cpp
  LIBS ribfarm_render)
