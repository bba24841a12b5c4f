# ribfarm: the farm's command line (submit, status, watch, ..., run: the embedded local farm).
add_library(ribfarm_client STATIC
  FarmClient.cpp
  JobFetch.cpp
  JobWatch.cpp
  JsonOutput.cpp
  KeygenCommand.cpp
  LocalFarm.cpp
)
find_package(nlohmann_json CONFIG REQUIRED)
target_include_directories(ribfarm_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ribfarm_client PUBLIC ribfarm_proto ribfarm_server ribfarm_worker CLI11::CLI11 PRIVATE ribfarm_slcomp nlohmann_json::nlohmann_json)
ribfarm_warnings(ribfarm_client)

add_executable(ribfarm main.cpp)
target_link_libraries(ribfarm PRIVATE ribfarm_client ribfarm_video ribfarm_cli)
ribfarm_warnings(ribfarm)
install(TARGETS ribfarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
