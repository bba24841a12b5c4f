# libribfarm_core: what every renderer layer uses: float vectors, colours, sample hashing,
# pixel filters.
add_library(ribfarm_core STATIC
  PixelFilter.cpp
)
ribfarm_warnings(ribfarm_core)
