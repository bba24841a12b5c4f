# The Python package (client/python): its pytest suites against the programs built here. The
# interpreter is one that has pytest (Debian's python3-pytest, with python3-zmq,
# python3-protobuf and python3-openimageio for the tests that need them: those skip, saying
# which module is missing, where it is not there).
set(RIBFARM_PYTEST_PYTHON "" CACHE FILEPATH "Python with pytest for the Python package's tests (found when empty)")
if(NOT RIBFARM_PYTEST_PYTHON)
  foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import pytest, zmq, google.protobuf"
                    RESULT_VARIABLE has_modules OUTPUT_QUIET ERROR_QUIET)
    if(has_modules EQUAL 0)
      set(RIBFARM_PYTEST_PYTHON ${candidate})
      break()
    endif()
  endforeach()
endif()

# Internal cache entries: tests/blender's tests use them too.
set(PYTHON_TESTS ${PROJECT_SOURCE_DIR}/client/python/tests CACHE INTERNAL "")
set(PYTHON_TEST_ENVIRONMENT
  RIBFARM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  RIBFARM_BIN_RIBFARM=$<TARGET_FILE:ribfarm>
  RIBFARM_BIN_RIBFARM_COORDINATOR=$<TARGET_FILE:ribfarm-coordinator>
  RIBFARM_BIN_RIBFARM_WORKER=$<TARGET_FILE:ribfarm-worker>
  RIBFARM_BIN_RIBTOOL=$<TARGET_FILE:ribtool>
  RIBFARM_BIN_RIBRENDER=$<TARGET_FILE:ribrender>
  RIBFARM_BIN_THESIS_SCENE=$<TARGET_FILE:thesis-scene>
  RIBFARM_BIN_PROTOC=${Protobuf_PROTOC_EXECUTABLE}
  PYTHONDONTWRITEBYTECODE=1
  CACHE INTERNAL "")
set(RIBFARM_PYTEST_FOUND ${RIBFARM_PYTEST_PYTHON} CACHE INTERNAL "")

# ribfarm_pytest(NAME FILE LABEL TIMEOUT): one pytest file (under client/python/tests, or a
# full path) as one ctest test (CMake functions are global: tests/blender uses it too).
function(ribfarm_pytest name file label timeout)
  if(NOT IS_ABSOLUTE ${file})
    set(file ${PYTHON_TESTS}/${file})
  endif()
  if(RIBFARM_PYTEST_FOUND)
    # A folder of its own for each test's files: pytest prunes the shared default one, under
    # suites that run at the same time too.
    add_test(NAME ${name} COMMAND ${RIBFARM_PYTEST_FOUND} -m pytest -q -rs -p no:cacheprovider
             --basetemp=${CMAKE_CURRENT_BINARY_DIR}/${name}.tmp ${file})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${PYTHON_TEST_ENVIRONMENT}")
  else()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo
             "skipped: no Python with pytest, zmq and google.protobuf (apt-get install python3-pytest python3-zmq python3-protobuf)")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()

ribfarm_pytest(python_ri test_ri.py unit 120)
ribfarm_pytest(python_job_source test_job_source.py unit 60)
ribfarm_pytest(python_client test_client.py unit 300)
ribfarm_pytest(python_readme_script test_readme_script.py unit 600)
