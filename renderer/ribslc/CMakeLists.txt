# ribslc: compiles RenderMan shading-language sources, and describes compiled shaders.
add_executable(ribslc main.cpp)
target_link_libraries(ribslc PRIVATE ribfarm_slcomp ribfarm_cli)
ribfarm_warnings(ribslc)
install(TARGETS ribslc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
