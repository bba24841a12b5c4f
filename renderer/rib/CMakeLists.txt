# libribfarm_rib: reading, writing and checking RIB. Shared by ribrender, the farm and ribtool.
add_library(ribfarm_rib STATIC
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
target_include_directories(ribfarm_rib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ribfarm_rib PUBLIC ZLIB::ZLIB)
ribfarm_warnings(ribfarm_rib)
