# libribfarm_web: the coordinator's web monitor (WebServer.h), its page built in from static/.
set(static_files ${CMAKE_CURRENT_SOURCE_DIR}/static/index.html ${CMAKE_CURRENT_SOURCE_DIR}/static/monitor.css
                 ${CMAKE_CURRENT_SOURCE_DIR}/static/monitor.js)
set(static_table ${CMAKE_CURRENT_BINARY_DIR}/StaticFileTable.cpp)
string(REPLACE ";" "|" static_list "${static_files}")
add_custom_command(OUTPUT ${static_table}
  COMMAND ${CMAKE_COMMAND} -DFILES=${static_list} -DOUTPUT=${static_table} -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedStatic.cmake
  DEPENDS ${static_files} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedStatic.cmake ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "the web monitor's page files" VERBATIM)

find_package(nlohmann_json CONFIG REQUIRED)
add_library(ribfarm_web STATIC
  ApiJson.cpp
  CoordinatorLink.cpp
  EventHub.cpp
  EventSampler.cpp
  StateDiff.cpp
  Thumbnails.cpp
  WebAuth.cpp
  WebServer.cpp
  WebSettings.cpp
  ${static_table}
)
# httplib as Debian builds it: with OpenSSL (SSLServer), so HTTPS costs no build of its own.
target_link_libraries(ribfarm_web PUBLIC ribfarm_server ribfarm_imageio nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
ribfarm_warnings(ribfarm_web)
