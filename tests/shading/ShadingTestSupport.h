#pragma once
// Scenes for the shading tests: RIB text rendered in memory (support/render/InMemoryRender.h),
// pixel helpers, small images written as textures, and the renders kept as PNGs (under the
// build directory, shading-renders/; docs/shaders/ holds copies of them).
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "renderer/core/Vector.h"
#include "renderer/display/ImageWriter.h"
#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::shading {
using core::Vec3f;
}

namespace ribfarm::shading::testing {

using image::RenderedImage;
using core::Vec3f;
using render::testing::pixel;
using render::testing::kEverySampleShaded;
using render::testing::renderOne;

inline Vec3f rgbAt(const RenderedImage& im, int x, int y) { return {pixel(im, x, y, 0), pixel(im, x, y, 1), pixel(im, x, y, 2)}; }
inline float luminance(Vec3f c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

// "Format w h 1", an orthographic camera onto [-2, 2] x [-2 h/w, 2 h/w] looking down +z from z = -5,
// one jittered sample per pixel unless `options` says otherwise.
inline std::string orthographicScene(int w, int h, const std::string& options, const std::string& world) {
  float aspect = float(h) / float(w);
  return "Format " + std::to_string(w) + " " + std::to_string(h) + " 1\nProjection \"orthographic\"\nScreenWindow -2 2 " +
         std::to_string(-2 * aspect) + " " + std::to_string(2 * aspect) + "\nPixelFilter \"box\" 1 1\n" + options +
         "Translate 0 0 5\nWorldBegin\n" + world + "WorldEnd\n";
}

// A per-process scratch directory (tests run in parallel).
inline std::filesystem::path scratchDir() {
  auto dir = std::filesystem::temp_directory_path() / ("ribfarm-shading-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes each of `shaders` (name, source) as NAME.sl in the scratch directory; returns the
// option that finds them there before the standard shaders.
inline std::string scratchShaders(std::initializer_list<std::pair<const char*, std::string>> shaders) {
  const std::string dir = scratchDir().string();
  for (const auto& [name, source] : shaders) std::ofstream(dir + "/" + name + ".sl") << source;
  return "Option \"searchpath\" \"shader\" [\"" + dir + ":&\"]\n";
}

// The image's coverage in pixels: the sum of its alpha.
inline double coverage(const RenderedImage& im) {
  double sum = 0;
  for (int y = im.y0; y < im.y0 + im.height; ++y)
    for (int x = im.x0; x < im.x0 + im.width; ++x) sum += pixel(im, x, y, 3);
  return sum;
}

// An RGB float image of w x h written to `name` in the scratch directory; returns its path.
inline std::string writeImage(const std::string& name, int w, int h, const std::function<Vec3f(int, int)>& at) {
  std::string path = (scratchDir() / name).string();
  std::vector<float> px(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Vec3f c = at(x, y);
      float* p = &px[(size_t(y) * size_t(w) + size_t(x)) * 3];
      p[0] = c.x;
      p[1] = c.y;
      p[2] = c.z;
    }
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
  if (!out || !out->open(path, spec)) return {};
  out->write_image(OIIO::TypeDesc::FLOAT, px.data());
  out->close();
  return path;
}

// Renders the one frame of `rib` and writes its displays into the scratch directory, as
// ribrender does: the files written (none when the RIB holds no frame).
inline std::vector<std::string> renderToDisplays(const std::string& rib) {
  auto frames = render::testing::scenes(rib);
  if (frames.size() != 1) return {};
  auto image = render::renderFrame(*frames[0], {}, {});
  if (!image) return {};
  return display::writeDisplays(*frames[0], *image, {scratchDir().string(), 0, {}}, {});
}

// Keeps a render as build/shading-renders/NAME.png (8-bit, clamped, background black).
inline void keepRender(const RenderedImage& im, const std::string& name) {
  auto dir = std::filesystem::path(RIBFARM_BINARY_DIR) / "shading-renders";
  std::filesystem::create_directories(dir);
  std::string path = (dir / (name + ".png")).string();
  std::vector<uint8_t> px(size_t(im.width) * size_t(im.height) * 3);
  for (size_t i = 0; i < size_t(im.width) * size_t(im.height); ++i)
    for (size_t c = 0; c < 3; ++c) px[i * 3 + c] = uint8_t(std::lround(255 * std::clamp(im.rgba[i * 4 + c], 0.f, 1.f)));
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(im.width, im.height, 3, OIIO::TypeDesc::UINT8);
  if (out && out->open(path, spec)) {
    out->write_image(OIIO::TypeDesc::UINT8, px.data());
    out->close();
  }
}

inline bool anyMessage(const std::vector<std::string>& messages, const std::string& part) {
  return std::any_of(messages.begin(), messages.end(), [&](const std::string& m) { return m.find(part) != std::string::npos; });
}

}  // namespace ribfarm::shading::testing
