# libribfarm_farm: what the farm's processes share besides the protocol: blob hashes and
# stores, directory locks, storage faults, the job's file tree (read from RIB) and the tile
# codec. It reads RIB through the graphics state and links no renderer library.
add_library(ribfarm_farm STATIC
  BlobHash.cpp
  BlobStore.cpp
  DirectoryLock.cpp
  JobPaths.cpp
  StorageFault.cpp
  TileCodec.cpp
)
target_link_libraries(ribfarm_farm PUBLIC ribfarm_proto ribfarm_state ribfarm_image PRIVATE PkgConfig::SODIUM zstd::libzstd_shared)
ribfarm_warnings(ribfarm_farm)
