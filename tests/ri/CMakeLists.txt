# Tests of the RenderMan C API (client/ri).
ribfarm_gtest(ri_api_test
  SOURCES RiTestSupport.cpp RiSceneTest.cpp RiEncodingTest.cpp RiErrorTest.cpp RiStandardTest.cpp
  LIBS ribfarm-ri ribfarm_rib
  LABELS unit)

# The RenderMan Companion style C program, built against the installed library.
add_executable(ri_companion_check CompanionCheck.cpp)
target_link_libraries(ri_companion_check PRIVATE ribfarm_rib)
ribfarm_warnings(ri_companion_check)

# A sanitized libribfarm-ri needs the sanitizer runtimes in the program that loads it.
set(RI_COMPANION_CFLAGS "")
if(RIBFARM_SANITIZE)
  set(RI_COMPANION_CFLAGS "-fsanitize=address,undefined")
  if(CMAKE_C_COMPILER_ID MATCHES "Clang")
    # The library is C++: its vptr and function checks live in the C++ part of the runtime.
    string(APPEND RI_COMPANION_CFLAGS " -fsanitize-link-c++-runtime -lstdc++")
  endif()
endif()
add_test(NAME ri_companion_pkgconfig
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/companion_test.sh
    ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_C_COMPILER} "${RI_COMPANION_CFLAGS}"
    ${CMAKE_CURRENT_SOURCE_DIR}/companion/shapes.c $<TARGET_FILE:ri_companion_check> $<TARGET_FILE:ribtool>)
set_tests_properties(ri_companion_pkgconfig PROPERTIES LABELS unit)
