# libribfarm_worker: the worker's connection, blob fetching and task rendering, and the
# ribfarm-worker daemon around it.
add_library(ribfarm_worker STATIC
  CrashRecord.cpp
  TaskMemory.cpp
  TaskRenderer.cpp
  Worker.cpp
)
target_link_libraries(ribfarm_worker PUBLIC ribfarm_proto ribfarm_farm ribfarm_render PRIVATE ribfarm_slexec)
target_compile_definitions(ribfarm_worker PRIVATE RIBFARM_VERSION="${PROJECT_VERSION}")
ribfarm_warnings(ribfarm_worker)

add_executable(ribfarm-worker main.cpp)
target_link_libraries(ribfarm-worker PRIVATE ribfarm_worker ribfarm_cli)
ribfarm_warnings(ribfarm-worker)
install(TARGETS ribfarm-worker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
