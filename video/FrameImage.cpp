#include <OpenImageIO/imageio.h>

#include "video/FramePixels.h"
#include "video/VideoError.h"

namespace ribfarm::video {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  std::string message = path;
  message.append(": reading the frame: ").append(why);
  throw VideoError(message);
}

}  // namespace

FrameImage readFrameImage(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) fail(path, OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) fail(path, "the image has no pixels");
  if (spec.depth > 1) fail(path, "a volume image is not a video frame");
  FrameImage image;
  image.width = spec.width;
  image.height = spec.height;
  size_t pixelCount = size_t(spec.width) * size_t(spec.height);
  int channels = std::min(spec.nchannels, 3);
  std::vector<uint8_t> read(pixelCount * size_t(channels));
  // Converts any stored type to 8 bits with OIIO's rounding; only the first channels are read.
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, read.data())) fail(path, in->geterror());
  image.rgb.resize(pixelCount * 3);
  for (size_t p = 0; p < pixelCount; ++p) {
    for (int c = 0; c < 3; ++c) {
      // Grey (one channel) or grey+alpha read as two: the first channel is the grey value.
      int source = channels == 3 ? c : 0;
      image.rgb[p * 3 + size_t(c)] = read[p * size_t(channels) + size_t(source)];
    }
  }
  return image;
}

}  // namespace ribfarm::video
