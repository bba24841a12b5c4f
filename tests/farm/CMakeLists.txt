# Tiles and the blob cache; a connection watch ended before its socket.
ribfarm_gtest(farm_unit_tests SOURCES tile_tests.cpp connection_watch_tests.cpp LIBS ribfarm_server)

# Real coordinator and worker processes on ipc, compared with ribrender.
ribfarm_gtest(farm_tests SOURCES farm_tests.cpp storage_fault_tests.cpp ri_stream_tests.cpp thesis_farm_tests.cpp
              frame_dependency_tests.cpp render_stop_tests.cpp
              command_line_tests.cpp run_daemons_tests.cpp
              LIBS ribfarm_test_farm ribfarm_farmclient ribfarm-ri ribfarm_thesis_scene PkgConfig::OIIO PkgConfig::HTTPLIB)
add_dependencies(farm_tests ribfarm)
if(RIBFARM_POSTGRESQL)
  target_link_libraries(farm_tests PRIVATE ribfarm_test_postgres)
  # Coordinators on one PostgreSQL database: the leader lease, standbys, takeover.
  target_sources(farm_tests PRIVATE standby_tests.cpp)
endif()
target_compile_definitions(farm_tests PRIVATE RIBFARM_BIN="$<TARGET_FILE:ribfarm>")
