#include "renderer/imageio/WriteImage.h"

#include "renderer/imageio/ImageModule.h"
#include "renderer/imageio/TiffWriter.h"

namespace ribfarm::imageio {

WriteResult writeImage(const std::string& path, const std::string& format, const ImageLayout& layout,
                       const std::vector<Attribute>& attributes, PixelType type, const void* pixels) {
  if (namesTiff(format) && tiffWriterTakes(layout, attributes)) return writeTiff(path, layout, attributes, type, pixels);
  return imageLibrary().write(path, format, layout, attributes, type, pixels);
}

}  // namespace ribfarm::imageio
