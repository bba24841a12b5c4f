# What the programs load: the coordinator stitches and writes frames without the renderer, so
# neither Embree nor the renderer's TBB; the worker renders, so both, which shows the check
# finds the libraries it looks for. readelf comes with binutils (build-essential).
set(renderer_libraries libembree libtbb)
add_test(NAME coordinator_loads_no_renderer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.sh $<TARGET_FILE:ribfarm-coordinator> absent ${renderer_libraries})
add_test(NAME worker_loads_renderer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.sh $<TARGET_FILE:ribfarm-worker> present ${renderer_libraries})
# ribslc binds no C++ library at start (its start-up is most of a short compile).
add_test(NAME ribslc_loads_no_cxx_library
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.sh $<TARGET_FILE:ribslc> absent libstdc++ libfmt)
# OpenImageIO (some 260 libraries) only through the image module, loaded when an image is read
# or written; the module itself links it, which shows the check finds it.
set(image_tests)
foreach(program ribrender ribfarm-worker ribfarm-coordinator ribfarm ribtool)
  add_test(NAME ${program}_loads_no_image_library
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.sh $<TARGET_FILE:${program}> absent libOpenImageIO)
  list(APPEND image_tests ${program}_loads_no_image_library)
endforeach()
add_test(NAME image_module_loads_image_library
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.sh $<TARGET_FILE:ribfarm-oiio> present libOpenImageIO)
# The installed ribrender finds the installed module when a render needs it, and says where it
# looked without it; a colour TIFF is written without it (but the sanitizer builds load it at
# start: renderer/ribrender/main.cpp).
add_test(NAME installed_ribrender_loads_image_module
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_image_module.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 $<IF:$<BOOL:${RIBFARM_SANITIZE}>,sanitized,plain>)
set_tests_properties(coordinator_loads_no_renderer worker_loads_renderer ribslc_loads_no_cxx_library
                     ${image_tests} image_module_loads_image_library
                     installed_ribrender_loads_image_module
                     PROPERTIES LABELS unit TIMEOUT 60)
