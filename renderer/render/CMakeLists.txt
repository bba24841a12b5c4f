# libribfarm_render: the renderer every tool shares (ribrender, the workers, the embedded
# farm): camera, sampling and filtering, the integrator over the shading system, buckets.
add_library(ribfarm_render STATIC
  Camera.cpp
  CameraSampler.cpp
  DepthFilter.cpp
  DisplacedSurface.cpp
  EmbreeDevice.cpp
  FrameRenderer.cpp
  ImagerPass.cpp
  IrradiancePrepass.cpp
  Integrator.cpp
  RenderScene.cpp
  ShadingCells.cpp
  SolidGeometry.cpp
  StaticGeometryCache.cpp
)
# libsodium's BLAKE2b keys the static-geometry cache (the farm's blob hashes use it too).
if(NOT TARGET PkgConfig::SODIUM)
  pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
endif()
target_link_libraries(ribfarm_render PUBLIC ribfarm_core ribfarm_geometry ribfarm_shading ribfarm_image TBB::tbb PRIVATE ribfarm_slexec PkgConfig::SODIUM fmt::fmt-header-only)
ribfarm_warnings(ribfarm_render)
