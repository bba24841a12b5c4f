# libribfarm_shading: the shading system (shader instances bound by name with typed
# parameters, shading globals, light loops, coordinate systems, textures, area lights) and
# the shaders written in C++ for it (renderer/shaders: the RenderMan standard shaders and the
# thesis shaders). The integrator in renderer/render drives it through ShadingContext.
add_library(ribfarm_shading STATIC
  AreaEmitter.cpp
  CasterBound.cpp
  CoordinateSystems.cpp
  FrameShading.cpp
  Illuminance.cpp
  MarchLight.cpp
  BoundParameters.cpp
  ShaderRegistry.cpp
  ShadingContext.cpp
  Texture.cpp
  ../shaders/AmbientLight.cpp
  ../shaders/AreaLight.cpp
  ../shaders/Background.cpp
  ../shaders/Bumpy.cpp
  ../shaders/Cielo.cpp
  ../shaders/CieloTrapecio.cpp
  ../shaders/Constant.cpp
  ../shaders/DefaultSurface.cpp
  ../shaders/DistantLight.cpp
  ../shaders/Fog.cpp
  ../shaders/Glass.cpp
  ../shaders/Ladrillo.cpp
  ../shaders/LuzDia.cpp
  ../shaders/MarmolAzul.cpp
  ../shaders/Matte.cpp
  ../shaders/Metal.cpp
  ../shaders/Nubes.cpp
  ../shaders/Plastic.cpp
  ../shaders/PointLight.cpp
  ../shaders/ShaderTable.cpp
  ../shaders/SkyModel.cpp
  ../shaders/SpotLight.cpp
)
target_include_directories(ribfarm_shading PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/renderer/shaders)
target_link_libraries(ribfarm_shading PUBLIC ribfarm_geometry ribfarm_sl PRIVATE ribfarm_atmosphere PkgConfig::OIIO)
ribfarm_warnings(ribfarm_shading)
