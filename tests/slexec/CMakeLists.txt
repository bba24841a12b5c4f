ribfarm_gtest(slexec_tests
  SOURCES BindingTest.cpp CorpusTest.cpp ImagerTest.cpp RuntimeTest.cpp StandardShadersTest.cpp
  LIBS ribfarm_slexec ribfarm_render ribfarm_reference_shaders)
add_dependencies(slexec_tests ribslc)  # BindingTest compiles with it
target_compile_definitions(slexec_tests PRIVATE RIBSLC="$<TARGET_FILE:ribslc>")
