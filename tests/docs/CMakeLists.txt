# The README's ```sh blocks as written: synopses against the programs' --help, benchmarks
# found where the README says, the rest skipped with a reason (readme_commands.sh). About
# 15 s on an idle 2-core machine, so CI runs it with the unit tests.
add_test(NAME readme_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.sh ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_BINARY_DIR})
set_tests_properties(readme_commands PROPERTIES LABELS unit TIMEOUT 300)
