# ribtool: convert, check, list and split RIB files (like PRMan's catrib).
add_executable(ribtool main.cpp)
target_link_libraries(ribtool PRIVATE ribfarm_rib ribfarm_state ribfarm_shading ribfarm_slexec ribfarm_farm ribfarm_cli)
ribfarm_warnings(ribtool)
install(TARGETS ribtool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
