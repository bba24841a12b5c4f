# Benchmarks print their figures; they assert nothing about time.
add_executable(bench_parse parse_bench.cpp)
target_link_libraries(bench_parse PRIVATE ribfarm_rib CLI11::CLI11)
ribfarm_warnings(bench_parse)

add_executable(bench_render render_bench.cpp)
target_link_libraries(bench_render PRIVATE ribfarm_render CLI11::CLI11)
ribfarm_warnings(bench_render)
