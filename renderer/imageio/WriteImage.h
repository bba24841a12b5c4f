#pragma once
// Writes an image file: a colour TIFF with libtiff alone (TiffWriter.h), so a render that
// writes one loads no image module; every other file through the image library's module.
#include <string>
#include <vector>

#include "renderer/imageio/ImageLibrary.h"

namespace ribfarm::imageio {

// As ImageLibrary::write: the pixels (of `type`, channels interleaved, top row first) to
// `path` in `format` (a format name, or a file name whose extension says it).
WriteResult writeImage(const std::string& path, const std::string& format, const ImageLayout& layout,
                       const std::vector<Attribute>& attributes, PixelType type, const void* pixels);

}  // namespace ribfarm::imageio
