# libribfarm-ri: the RenderMan Interface C API (ri.h), writing RIB through ribfarm_rib.
# ri.h and the requests' entry points are generated from renderer/rib/Requests.ri, into this
# folder's place under the build root: the project includes "client/ri/ri.h".
set(RI_DESCRIPTION ${PROJECT_SOURCE_DIR}/renderer/rib/Requests.ri)
set(RI_GENERATOR ${PROJECT_SOURCE_DIR}/renderer/rib/generate_requests.py)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ri.h ${CMAKE_CURRENT_BINARY_DIR}/RiRequests.cpp
  COMMAND Python3::Interpreter ${RI_GENERATOR} c-api ${RI_DESCRIPTION} ${CMAKE_CURRENT_SOURCE_DIR}/ri.h.in
          ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS ${RI_GENERATOR} ${RI_DESCRIPTION} ri.h.in
  COMMENT "Generating ri.h and the RI entry points from Requests.ri"
  VERBATIM)

add_library(ribfarm-ri SHARED
  ${CMAKE_CURRENT_BINARY_DIR}/ri.h
  ${CMAKE_CURRENT_BINARY_DIR}/RiRequests.cpp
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
# A program that links the C API includes <ri.h>, as it does from an install; the project's
# own sources include "client/ri/ri.h" over the include root.
target_include_directories(ribfarm-ri PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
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
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ri.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ribfarm)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ribfarm-ri.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
