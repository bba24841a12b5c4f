# libribfarm_sl: the math builtins of the RenderMan shading language (noise family, spline,
# smoothstep/filterstep/mix/mod/clamp, fBm, per-sample random) for the shading system.
add_library(ribfarm_sl STATIC
  Fbm.cpp
  Noise.cpp
  NoiseLanes.cpp
  Spline.cpp
)
target_link_libraries(ribfarm_sl PUBLIC ribfarm_core)
ribfarm_warnings(ribfarm_sl)
# The one-point noise and its many-point kernels give the same bits on every instruction set
# only if no multiply and add is fused.
set_source_files_properties(Noise.cpp NoiseLanes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
