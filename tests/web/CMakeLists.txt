# The coordinator's web monitor: its parts without sockets (the API's JSON, actions, events,
# the token), a real coordinator's API and event stream over HTTP, and the page in a real
# browser (headless Chromium through Selenium; skipped, saying so, where either is missing).
ribfarm_gtest(web_unit_tests SOURCES web_api_tests.cpp LIBS ribfarm_web)

find_package(nlohmann_json CONFIG REQUIRED)
ribfarm_gtest(web_tests SOURCES web_monitor_tests.cpp LIBS ribfarm_test_farm ribfarm_farmclient PkgConfig::HTTPLIB)
target_link_libraries(web_tests PRIVATE nlohmann_json::nlohmann_json)

# Debian's python3, which python3-selenium is installed for (another python3 may come first on PATH).
find_program(RIBFARM_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME web_monitor_browser
         COMMAND ${RIBFARM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web_monitor_browser_test.py
                 --coordinator $<TARGET_FILE:ribfarm-coordinator> --worker $<TARGET_FILE:ribfarm-worker>
                 --ribfarm $<TARGET_FILE:ribfarm> --scene ${PROJECT_SOURCE_DIR}/tests/web/watchable.rib)
# 77: chromium, chromium-driver or python3-selenium is not installed (the test says which).
set_tests_properties(web_monitor_browser PROPERTIES LABELS unit TIMEOUT 240 SKIP_RETURN_CODE 77)
