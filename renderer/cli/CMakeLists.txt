# ribfarm_cli: the command-line conventions every program shares (exit codes, parsing).
add_library(ribfarm_cli INTERFACE)
target_link_libraries(ribfarm_cli INTERFACE CLI11::CLI11)
