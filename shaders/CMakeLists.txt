# The standard shaders of RISpec 3.2 appendix A in the shading language, compiled by ribslc at
# build time (a shader that does not compile fails the build) and installed as .rso with their
# sources to share/ribfarm/shaders.
file(GLOB RIBFARM_STANDARD_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sl)
set(compiled)
foreach(source ${RIBFARM_STANDARD_SHADERS})
  get_filename_component(name ${source} NAME_WE)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/${name}.rso)
  add_custom_command(OUTPUT ${output}
    COMMAND ribslc --Werror -o ${output} ${source}
    DEPENDS ribslc ${source}
    COMMENT "ribslc ${name}.sl")
  list(APPEND compiled ${output})
endforeach()
add_custom_target(standard_shaders ALL DEPENDS ${compiled})
install(FILES ${compiled} ${RIBFARM_STANDARD_SHADERS} DESTINATION ${CMAKE_INSTALL_DATADIR}/ribfarm/shaders)
