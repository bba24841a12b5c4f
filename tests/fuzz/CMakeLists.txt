# The reader's fuzz target. Always built as a replay driver over the regression inputs and the
# corpus; with RIBFARM_FUZZ (clang) also as a libFuzzer binary run for a bounded time.
add_executable(fuzz_rib_reader_replay FuzzRibReader.cpp ReplayMain.cpp)
target_link_libraries(fuzz_rib_reader_replay PRIVATE ribfarm_rib)
ribfarm_warnings(fuzz_rib_reader_replay)
add_test(NAME fuzz_rib_reader_regressions
  COMMAND fuzz_rib_reader_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${PROJECT_SOURCE_DIR}/scenes/corpus)
set_tests_properties(fuzz_rib_reader_regressions PROPERTIES LABELS unit)

set(RIBFARM_FUZZ_SECONDS 60 CACHE STRING "How long the bounded fuzzing test runs")
if(RIBFARM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RIBFARM_FUZZ needs clang (configure with CXX=clang++)")
  endif()
  add_executable(fuzz_rib_reader FuzzRibReader.cpp)
  target_link_libraries(fuzz_rib_reader PRIVATE ribfarm_rib)
  target_compile_options(fuzz_rib_reader PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_rib_reader PRIVATE -fsanitize=fuzzer)
  ribfarm_warnings(fuzz_rib_reader)
  # Fresh working corpus each run, seeded with the regressions and the scene corpus; a crash
  # leaves its input in the build tree (crash-*) to be copied into regressions/.
  add_test(NAME fuzz_rib_reader_bounded
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
      $<TARGET_FILE:fuzz_rib_reader> -max_total_time=${RIBFARM_FUZZ_SECONDS} -rss_limit_mb=2048
      -max_len=65536 -timeout=10 -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/
      ${CMAKE_CURRENT_BINARY_DIR}/work-corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${PROJECT_SOURCE_DIR}/scenes/corpus)
  set_tests_properties(fuzz_rib_reader_bounded PROPERTIES LABELS fuzz TIMEOUT 600
    FIXTURES_REQUIRED fuzz_corpus)
  add_test(NAME fuzz_rib_reader_corpus_setup
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/work-corpus)
  set_tests_properties(fuzz_rib_reader_corpus_setup PROPERTIES FIXTURES_SETUP fuzz_corpus LABELS fuzz)
endif()
