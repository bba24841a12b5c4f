#pragma once
// Writes a rendered RGB or RGBA picture as TIFF with libtiff itself, without the image
// library's module: the picture most renders write costs libtiff's dozen libraries instead of
// OpenImageIO's 260 (a quarter of a second and 130 MB a process). The file is the one
// OpenImageIO would write for the same layout (its origin, full size, associated alpha,
// deflate compression), and reads back the same through it.
#include <string>
#include <vector>

#include "renderer/imageio/ImageLibrary.h"

namespace ribfarm::imageio {

// Whether `format` (a format name, or a file name whose extension says it) names TIFF.
bool namesTiff(const std::string& format);

// Whether writeTiff writes this picture: three colour channels R, G, B and maybe A after
// them, and no attribute libtiff cannot carry the way the image library does (matrices).
bool tiffWriterTakes(const ImageLayout& layout, const std::vector<Attribute>& attributes);

// Writes the pixels (of `type`, channels interleaved, top row first) to `path`. The
// attribute "Software" becomes the TIFF tag; other int, float and string attributes are
// the image library's own and are left out.
WriteResult writeTiff(const std::string& path, const ImageLayout& layout, const std::vector<Attribute>& attributes,
                      PixelType type, const void* pixels);

}  // namespace ribfarm::imageio
