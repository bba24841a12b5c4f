ribfarm_gtest(shading_tests
  SOURCES CasterBoundTest.cpp IrradianceCacheTest.cpp IrradianceCacheFileTest.cpp IrradianceGradientsTest.cpp GlobalIlluminationTest.cpp ConventionsTest.cpp ParameterTest.cpp ShadingContextTest.cpp LightTest.cpp PixieComparisonTest.cpp BroadSolarTest.cpp SurfaceTest.cpp DisplacementTest.cpp MeshDisplacementTest.cpp ShadowTest.cpp ShadowMapTest.cpp AreaLightTest.cpp VolumeTest.cpp SkyTest.cpp EnvironmentTest.cpp TextureFilterTest.cpp
  LIBS ribfarm_render ribfarm_display ribfarm_slexec ribfarm_standard_shaders PkgConfig::OIIO)
add_dependencies(shading_tests ribrender)  # BroadSolarTest renders through it
