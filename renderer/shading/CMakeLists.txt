# libribfarm_shading: the shading system (shader instances bound by name with typed
# parameters, shading globals, light loops, coordinate systems, textures, area lights). The
# shaders themselves are the shading language's (renderer/slexec, shaders/); the integrator in
# renderer/render drives them through ShadingContext.
add_library(ribfarm_shading STATIC
  AreaEmitter.cpp
  CasterBound.cpp
  CoordinateSystems.cpp
  FrameShading.cpp
  GatherSettings.cpp
  IrradianceCache.cpp
  IrradianceCacheFile.cpp
  IrradianceGradients.cpp
  Illuminance.cpp
  MarchLight.cpp
  BoundParameters.cpp
  ShaderRegistry.cpp
  ShadingContext.cpp
  ShadowMap.cpp
  Texture.cpp
  TextureFile.cpp
)
target_link_libraries(ribfarm_shading PUBLIC ribfarm_geometry ribfarm_sl PRIVATE ribfarm_imageio zstd::libzstd_shared)
ribfarm_warnings(ribfarm_shading)
