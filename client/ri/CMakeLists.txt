# libribfarm-ri: the RenderMan Interface C API (ri.h), writing RIB through ribfarm_rib.
add_library(ribfarm-ri SHARED
  ri.cpp
  CoordinatorSocket.cpp
  RiBasis.cpp
  RiCall.cpp
  RiContext.cpp
  RiError.cpp
  RiFilters.cpp
  RiOutput.cpp
  RiParams.cpp
  RiProcedurals.cpp
  RiSession.cpp
  RiTokens.cpp
)
target_include_directories(ribfarm-ri PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ribfarm>)
target_link_libraries(ribfarm-ri PRIVATE ribfarm_rib)
# Only the C API is exported: the C++ inside (ours and ribfarm_rib's, linked in statically)
# stays private, so a program that also links ribfarm_rib gets no second copy of its symbols.
set_target_properties(ribfarm-ri PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(ribfarm-ri PRIVATE -Wl,--exclude-libs,ALL)
ribfarm_warnings(ribfarm-ri)

# pkg-config file, relocatable: paths are relative to where it is installed, so that
# `cmake --install --prefix DIR` gives a working DIR/lib/pkgconfig/ribfarm-ri.pc.
file(RELATIVE_PATH RI_PC_TO_PREFIX "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
string(REGEX REPLACE "/$" "" RI_PC_TO_PREFIX "${RI_PC_TO_PREFIX}")
configure_file(ribfarm-ri.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ribfarm-ri.pc @ONLY)

install(TARGETS ribfarm-ri LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ri.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ribfarm)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ribfarm-ri.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
