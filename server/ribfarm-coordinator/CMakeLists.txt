# ribfarm-coordinator: the coordinator daemon around libribfarm_server.
add_executable(ribfarm-coordinator main.cpp)
target_link_libraries(ribfarm-coordinator PRIVATE ribfarm_server ribfarm_web ribfarm_imageio ribfarm_cli)
if(RIBFARM_POSTGRESQL)
  target_compile_definitions(ribfarm-coordinator PRIVATE RIBFARM_POSTGRESQL)
endif()
ribfarm_warnings(ribfarm-coordinator)
install(TARGETS ribfarm-coordinator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
