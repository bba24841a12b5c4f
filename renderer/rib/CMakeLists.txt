# libribfarm_rib: reading, writing and checking RIB. Shared by ribrender, the farm and ribtool.
# The request ids, their table and the named argument views, from the description; written
# to this folder's place under the build root, so they are included as "renderer/rib/NAME".
set(RIB_GENERATED
  ${CMAKE_CURRENT_BINARY_DIR}/RequestIds.h
  ${CMAKE_CURRENT_BINARY_DIR}/RequestTable.inc
  ${CMAKE_CURRENT_BINARY_DIR}/ArgumentViews.h)
add_custom_command(
  OUTPUT ${RIB_GENERATED}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/generate_requests.py tables
          ${CMAKE_CURRENT_SOURCE_DIR}/Requests.ri ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS generate_requests.py Requests.ri
  COMMENT "Generating the request tables from Requests.ri"
  VERBATIM)

add_library(ribfarm_rib STATIC
  ${RIB_GENERATED}
  BinaryRibDecoder.cpp
  Declaration.cpp
  Diagnostics.cpp
  FrameSplitter.cpp
  PrimitiveCounts.cpp
  PrintableText.cpp
  References.cpp
  Request.cpp
  RequestAssembler.cpp
  RequestId.cpp
  RibLexer.cpp
  RibParser.cpp
  RibReader.cpp
  RibWriter.cpp
  Signature.cpp
  Validator.cpp
)
target_link_libraries(ribfarm_rib PUBLIC ZLIB::ZLIB)
ribfarm_warnings(ribfarm_rib)
