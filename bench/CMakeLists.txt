# Benchmarks print their figures; they assert nothing about time.
add_executable(bench_parse parse_bench.cpp)
target_link_libraries(bench_parse PRIVATE ribfarm_rib CLI11::CLI11)
ribfarm_warnings(bench_parse)

add_executable(bench_render render_bench.cpp)
target_link_libraries(bench_render PRIVATE ribfarm_render ribfarm_slexec CLI11::CLI11)
ribfarm_warnings(bench_render)

# Report plots: the benchmarks that write them run their script in bench/plots/ (matplotlib)
# on the CSV they wrote.
add_library(ribfarm_bench_plot STATIC support/PlotScript.cpp)
target_compile_definitions(ribfarm_bench_plot PRIVATE RIBFARM_PLOT_PYTHON="${RIBFARM_PLOT_PYTHON}"
                           RIBFARM_PLOT_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/plots")
ribfarm_warnings(ribfarm_bench_plot)

add_executable(bench_sampling_error sampling_error.cpp)
target_link_libraries(bench_sampling_error PRIVATE ribfarm_render ribfarm_bench_plot PkgConfig::OIIO CLI11::CLI11)
ribfarm_warnings(bench_sampling_error)

# The irradiance cache's error against time on the Cornell box, against brute force (CSV, PNG).
add_executable(bench_gi_accuracy gi_accuracy.cpp)
target_link_libraries(bench_gi_accuracy PRIVATE ribfarm_render ribfarm_bench_plot PkgConfig::OIIO CLI11::CLI11)
target_compile_definitions(bench_gi_accuracy PRIVATE RIBFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ribfarm_warnings(bench_gi_accuracy)

# The thesis frame with ribrender per sky model, and the video encoder's frames per second.
add_executable(bench_thesis_frame thesis_frame.cpp)
target_link_libraries(bench_thesis_frame PRIVATE ribfarm_thesis_scene CLI11::CLI11)
target_compile_definitions(bench_thesis_frame PRIVATE RIBFARM_RIBRENDER="$<TARGET_FILE:ribrender>")
add_dependencies(bench_thesis_frame ribrender)
ribfarm_warnings(bench_thesis_frame)

add_executable(bench_video_encode video_encode.cpp)
target_link_libraries(bench_video_encode PRIVATE ribfarm_video CLI11::CLI11)
ribfarm_warnings(bench_video_encode)

# ribrender against Pixie (../shared/peers) on the same scenes, alternated, and ribrender's
# start-up (docs/render-performance.md).
add_executable(bench_peers peers.cpp)
target_link_libraries(bench_peers PRIVATE ribfarm_thesis_scene CLI11::CLI11)
target_compile_definitions(bench_peers PRIVATE RIBFARM_RIBRENDER="$<TARGET_FILE:ribrender>"
  RIBFARM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
add_dependencies(bench_peers ribrender)
ribfarm_warnings(bench_peers)

# Ten-million-triangle frames, generated and instanced, through whole ribrender processes:
# wall time and peak memory (docs/render-performance.md).
add_executable(bench_big_scene big_scene.cpp)
target_link_libraries(bench_big_scene PRIVATE ribfarm-ri CLI11::CLI11)
target_compile_definitions(bench_big_scene PRIVATE RIBFARM_RIBRENDER="$<TARGET_FILE:ribrender>")
add_dependencies(bench_big_scene ribrender)
ribfarm_warnings(bench_big_scene)

# Optical-depth error against time for the thesis sky methods (table, CSV, PNG).
add_executable(bench_sky_accuracy sky_accuracy.cpp sky_image_accuracy.cpp)
target_link_libraries(bench_sky_accuracy PRIVATE ribfarm_atmosphere ribfarm_sl ribfarm_bench_plot CLI11::CLI11)
ribfarm_warnings(bench_sky_accuracy)

# Where a farm benchmark's processes spent their CPU time.
add_library(ribfarm_bench_process_cpu STATIC support/ProcessCpu.cpp)
ribfarm_warnings(ribfarm_bench_process_cpu)

# The farm: coordinator dispatch throughput with no-op tasks.
add_executable(bench_farm_dispatch farm_dispatch.cpp)
target_link_libraries(bench_farm_dispatch PRIVATE ribfarm_farmclient ribfarm_server ribfarm_worker CLI11::CLI11)
if(RIBFARM_POSTGRESQL)
  target_link_libraries(bench_farm_dispatch PRIVATE ribfarm_test_postgres)  # its own server, to compare with
endif()
ribfarm_warnings(bench_farm_dispatch)

# What each shading feature costs (no atmosphere, no volume work; no lights, no shadow marching).
add_executable(bench_shading_cost shading_cost.cpp)
target_link_libraries(bench_shading_cost PRIVATE ribfarm_render CLI11::CLI11)
ribfarm_warnings(bench_shading_cost)

# Shading reuse on camera rays against per-sample shading: times, shading points, error.
add_executable(bench_shading_reuse shading_reuse.cpp)
target_link_libraries(bench_shading_reuse PRIVATE ribfarm_render CLI11::CLI11)
target_compile_definitions(bench_shading_reuse PRIVATE RIBFARM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
ribfarm_warnings(bench_shading_reuse)

# True displacement against the same shader as bump only.
add_executable(bench_displacement displacement.cpp)
target_link_libraries(bench_displacement PRIVATE ribfarm_render CLI11::CLI11)
ribfarm_warnings(bench_displacement)

# The farm: parallel efficiency of 1 vs 2 workers, time from a worker's death to its rerun,
# and the main job's 1-to-2-worker scaling against ribrender's 1-to-2-thread scaling.
add_executable(bench_farm_scaling farm_scaling.cpp)
target_link_libraries(bench_farm_scaling PRIVATE ribfarm_farmclient ribfarm_bench_process_cpu ribfarm_thesis_scene CLI11::CLI11)
target_compile_definitions(bench_farm_scaling PRIVATE RIBFARM_COORDINATOR_BIN="$<TARGET_FILE:ribfarm-coordinator>"
                           RIBFARM_WORKER_BIN="$<TARGET_FILE:ribfarm-worker>" RIBFARM_BIN="$<TARGET_FILE:ribfarm>"
                           RIBRENDER_BIN="$<TARGET_FILE:ribrender>")
add_dependencies(bench_farm_scaling ribfarm-coordinator ribfarm-worker ribfarm ribrender)
ribfarm_warnings(bench_farm_scaling)

# The coordinator against a simulated fleet of thousands of no-op workers (docs/scaling.md).
add_executable(bench_fleet_sim fleet_sim.cpp support/SimulatedFleet.cpp)
target_link_libraries(bench_fleet_sim PRIVATE ribfarm_farmclient ribfarm_bench_process_cpu CLI11::CLI11)
target_compile_definitions(bench_fleet_sim PRIVATE RIBFARM_COORDINATOR_BIN="$<TARGET_FILE:ribfarm-coordinator>")
add_dependencies(bench_fleet_sim ribfarm-coordinator)
ribfarm_warnings(bench_fleet_sim)

# The shading language against the C++ shaders, batched against one point, ribslc against sdrc.
add_executable(bench_shading_language shading_language.cpp)
target_link_libraries(bench_shading_language PRIVATE ribfarm_render ribfarm_slexec ribfarm_reference_shaders ribfarm_thesis_scene CLI11::CLI11)
target_compile_definitions(bench_shading_language PRIVATE RIBFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RIBFARM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared" RIBFARM_RIBSLC="$<TARGET_FILE:ribslc>")
add_dependencies(bench_shading_language ribslc)
ribfarm_warnings(bench_shading_language)

# Blobby's silhouette error against build time; a CSG solid's cost beside its plain sphere.
add_executable(bench_solids_accuracy solids_accuracy.cpp)
target_link_libraries(bench_solids_accuracy PRIVATE ribfarm_render CLI11::CLI11)
ribfarm_warnings(bench_solids_accuracy)
