# libribfarm_reference_shaders: the standard and thesis shaders written in C++, which the
# tests and benchmarks hold the shading-language runtime to (ReferenceShaders.h).
add_library(ribfarm_reference_shaders STATIC
  AmbientLight.cpp
  AreaLight.cpp
  Background.cpp
  Bumpy.cpp
  Cielo.cpp
  CieloTrapecio.cpp
  Constant.cpp
  DefaultSurface.cpp
  DistantLight.cpp
  Fog.cpp
  Glass.cpp
  Ladrillo.cpp
  LuzDia.cpp
  MarmolAzul.cpp
  Matte.cpp
  Metal.cpp
  Nubes.cpp
  Plastic.cpp
  PointLight.cpp
  ReferenceShaders.cpp
  SkyModel.cpp
  SpotLight.cpp
)
target_link_libraries(ribfarm_reference_shaders PUBLIC ribfarm_shading PRIVATE ribfarm_slexec ribfarm_atmosphere)
ribfarm_warnings(ribfarm_reference_shaders)
