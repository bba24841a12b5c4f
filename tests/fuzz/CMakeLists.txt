# Fuzz targets. Each is always built as a replay driver over its regression inputs and seed
# corpus; with RIBFARM_FUZZ (clang) also as a libFuzzer binary run for a bounded time.
set(RIBFARM_FUZZ_SECONDS 60 CACHE STRING "How long each bounded fuzzing test runs")
if(RIBFARM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RIBFARM_FUZZ needs clang (configure with CXX=clang++)")
endif()

# ribfarm_fuzz_target(NAME SOURCE LIBS ... SEEDS dirs...)
function(ribfarm_fuzz_target name source)
  cmake_parse_arguments(F "" "" "LIBS;SEEDS" ${ARGN})
  add_executable(${name}_replay ${source} ReplayMain.cpp)
  target_link_libraries(${name}_replay PRIVATE ${F_LIBS})
  ribfarm_warnings(${name}_replay)
  add_test(NAME ${name}_regressions COMMAND ${name}_replay ${F_SEEDS})
  set_tests_properties(${name}_regressions PROPERTIES LABELS unit)
  if(NOT RIBFARM_FUZZ)
    return()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  ribfarm_warnings(${name})
  # Fresh working corpus each run, seeded; a crash leaves its input in the build tree
  # (crash-*) to be copied into the regressions.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}-corpus)
  add_test(NAME ${name}_bounded
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
      $<TARGET_FILE:${name}> -max_total_time=${RIBFARM_FUZZ_SECONDS} -rss_limit_mb=2048
      -max_len=65536 -timeout=10 -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/
      ${work} ${F_SEEDS})
  set_tests_properties(${name}_bounded PROPERTIES LABELS fuzz TIMEOUT 600 FIXTURES_REQUIRED ${name}_corpus)
  add_test(NAME ${name}_corpus_setup COMMAND ${CMAKE_COMMAND} -E make_directory ${work})
  set_tests_properties(${name}_corpus_setup PROPERTIES FIXTURES_SETUP ${name}_corpus LABELS fuzz)
endfunction()

ribfarm_fuzz_target(fuzz_rib_reader FuzzRibReader.cpp LIBS ribfarm_rib
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${PROJECT_SOURCE_DIR}/scenes/corpus)
ribfarm_fuzz_target(fuzz_shader_compiler FuzzShaderCompiler.cpp LIBS ribfarm_slexec
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/sl-regressions ${PROJECT_SOURCE_DIR}/shaders)
