# libribfarm_image: what every layer that handles pixels shares, with no dependency of its
# own: the rendered window, the pixels of a crop window, the --frames selection, image
# comparison. The farm carries its tiles without linking the renderer.
add_library(ribfarm_image STATIC
  CropWindow.cpp
  FrameSelection.cpp
  ImageDifference.cpp
)
ribfarm_warnings(ribfarm_image)
