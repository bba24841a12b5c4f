# libribfarm_proto: the farm's contract (ribfarm.proto) and its wire helpers: the envelope
# framing on ZeroMQ, endpoints, CURVE keys, unguessable tokens. It links no renderer library.
add_library(ribfarm_proto STATIC
  CurveKeys.cpp
  Endpoint.cpp
  SecureRandom.cpp
  Wire.cpp
)
protobuf_generate(TARGET ribfarm_proto LANGUAGE cpp PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/ribfarm.proto
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_sources(ribfarm_proto PRIVATE ribfarm.proto)
target_link_libraries(ribfarm_proto PUBLIC protobuf::libprotobuf cppzmq PkgConfig::SODIUM CLI11::CLI11)
ribfarm_warnings(ribfarm_proto)
