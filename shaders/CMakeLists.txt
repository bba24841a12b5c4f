# The shaders in the shading language, compiled by ribslc at build time (a shader that does not
# compile fails the build), built into the renderer (libribfarm_standard_shaders, the table of
# StandardShaders.h) and installed as .rso with their sources to share/ribfarm/shaders:
#   *.sl         the standard shaders of RISpec 3.2 appendix A and BMRT's glass (warnings are
#                errors);
#   thesis/*.sl  the thesis shaders as printed, quirks included and warnings not shown (cielo with
#                the corrected optical depths behind its "model" parameter).
function(ribfarm_compile_shaders folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.sl)
  set(compiled)
  set(names)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    set(output ${CMAKE_CURRENT_BINARY_DIR}/${name}.rso)
    add_custom_command(OUTPUT ${output}
      COMMAND ribslc ${ARGN} -o ${output} ${source}
      DEPENDS ribslc ${source}
      COMMENT "ribslc ${folder}/${name}.sl")
    list(APPEND compiled ${output})
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${source})
    list(APPEND names ${relative})
  endforeach()
  set(compiled_shaders ${compiled_shaders} ${compiled} PARENT_SCOPE)
  set(shader_sources ${shader_sources} ${names} PARENT_SCOPE)
  install(FILES ${compiled} ${sources} DESTINATION ${CMAKE_INSTALL_DATADIR}/ribfarm/shaders)
endfunction()

set(compiled_shaders)
set(shader_sources)
ribfarm_compile_shaders(. --Werror)
ribfarm_compile_shaders(thesis -q)

set(table ${CMAKE_CURRENT_BINARY_DIR}/StandardShaderTable.cpp)
string(REPLACE ";" "|" rso_list "${compiled_shaders}")
string(REPLACE ";" "|" source_list "${shader_sources}")
add_custom_command(OUTPUT ${table}
  COMMAND ${CMAKE_COMMAND} -DRSO=${rso_list} -DSOURCES=${source_list} -DOUTPUT=${table}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedShaders.cmake
  DEPENDS ${compiled_shaders} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedShaders.cmake ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "the table of the standard shaders" VERBATIM)
add_library(ribfarm_standard_shaders STATIC ${table})
ribfarm_warnings(ribfarm_standard_shaders)
