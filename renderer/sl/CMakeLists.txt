# libribfarm_sl: the math builtins of the RenderMan shading language (noise family, spline,
# smoothstep/filterstep/mix/mod/clamp, fBm, per-sample random) for the shading system.
add_library(ribfarm_sl STATIC
  Fbm.cpp
  Noise.cpp
  Spline.cpp
)
target_include_directories(ribfarm_sl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ribfarm_sl PUBLIC ribfarm_core)
ribfarm_warnings(ribfarm_sl)
