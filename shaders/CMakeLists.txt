# The shaders in the shading language, compiled by ribslc at build time (a shader that does not
# compile fails the build) and installed as .rso with their sources to share/ribfarm/shaders:
#   *.sl         the standard shaders of RISpec 3.2 appendix A (warnings are errors);
#   thesis/*.sl  the thesis shaders as printed, quirks included and warnings not shown (cielo with
#                the corrected optical depths behind its "model" parameter).
function(ribfarm_compile_shaders folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.sl)
  set(compiled)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    set(output ${CMAKE_CURRENT_BINARY_DIR}/${name}.rso)
    add_custom_command(OUTPUT ${output}
      COMMAND ribslc ${ARGN} -o ${output} ${source}
      DEPENDS ribslc ${source}
      COMMENT "ribslc ${folder}/${name}.sl")
    list(APPEND compiled ${output})
  endforeach()
  set(compiled_shaders ${compiled_shaders} ${compiled} PARENT_SCOPE)
  install(FILES ${compiled} ${sources} DESTINATION ${CMAKE_INSTALL_DATADIR}/ribfarm/shaders)
endfunction()

set(compiled_shaders)
ribfarm_compile_shaders(. --Werror)
ribfarm_compile_shaders(thesis -q)
add_custom_target(standard_shaders ALL DEPENDS ${compiled_shaders})
