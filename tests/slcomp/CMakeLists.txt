ribfarm_gtest(slcomp_tests
  SOURCES PreprocessorTest.cpp ParserTest.cpp CheckerTest.cpp CompiledShaderTest.cpp
  LIBS ribfarm_slcomp)
add_dependencies(slcomp_tests ribslc)  # the command-line tests run it
target_compile_definitions(slcomp_tests PRIVATE RIBSLC="$<TARGET_FILE:ribslc>")
