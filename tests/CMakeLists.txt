# Test suites. Labels: "unit" (fast, always in CI), "fuzz" (bounded fuzzing run, in CI),
# "slow" (long runs, not in CI by default). tests/docs runs the README's commands and tests/layers
# the layer check (unit), tests/linkage what the daemons and ribslc load (unit).
find_package(GTest REQUIRED)
include(GoogleTest)

set(RIBFARM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Read-only reference material (thesis, real RIB files)")

# ribfarm_gtest(NAME SOURCES ... LIBS ... [LABELS ...])
function(ribfarm_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    RIBFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RIBFARM_SHARED_DIR="${RIBFARM_SHARED_DIR}"
    RIBFARM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  ribfarm_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 120)
endfunction()

# What several suites share (tests/support); each suite links the part it uses.
add_subdirectory(support/farm)

foreach(suite rib state ri fuzz imageio quadrics meshes render solids sl slcomp slexec atmosphere video thesis server farm web shading faults security docs plots layers linkage python blender)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
