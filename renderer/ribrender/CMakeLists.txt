# ribrender: renders every frame of a RIB file to its displays.
add_executable(ribrender main.cpp)
target_link_libraries(ribrender PRIVATE ribfarm_render ribfarm_display ribfarm_cli)
# The sanitizer builds load the image module at start (main.cpp says why).
target_compile_definitions(ribrender PRIVATE RIBFARM_SANITIZED=$<BOOL:${RIBFARM_SANITIZE}>)
ribfarm_warnings(ribrender)
install(TARGETS ribrender RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
