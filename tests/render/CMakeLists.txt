ribfarm_gtest(render_tests
  SOURCES PixelFilterTest.cpp SamplingTest.cpp RenderTest.cpp MotionBlurTest.cpp GeometryCacheTest.cpp
  LIBS ribfarm_render)
