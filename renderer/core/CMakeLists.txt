# libribfarm_core: what every renderer layer uses: float vectors, colours, sample hashing,
# pixel filters.
add_library(ribfarm_core STATIC
  PixelFilter.cpp
)
target_include_directories(ribfarm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ribfarm_warnings(ribfarm_core)
