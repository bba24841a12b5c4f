# libribfarm_display: writing a frame's Display outputs through OpenImageIO, as the frame
# scene describes them (exposure, quantizing, modes, file names). ribrender and the
# coordinator write frames through it.
add_library(ribfarm_display STATIC
  ImageWriter.cpp
)
target_link_libraries(ribfarm_display PUBLIC ribfarm_image ribfarm_state PRIVATE ribfarm_core ribfarm_imageio)
ribfarm_warnings(ribfarm_display)
