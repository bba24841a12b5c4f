#pragma once
// The solids suite's scenes: an orthographic camera looking down +z at the origin over the
// screen window [-2, 2]^2 (100 pixels a unit at 400 pixels), and what its pictures measure.
#include <cmath>
#include <string>

#include "tests/support/render/ImageChecks.h"
#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::render::solids {

inline std::string orthographic(int res, const std::string& world, const std::string& options = "") {
  return "Format " + std::to_string(res) + " " + std::to_string(res) + " 1\nProjection \"orthographic\"\n"
         "ScreenWindow -2 2 -2 2\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\n" + options +
         "Translate 0 0 5\nWorldBegin\n" + world + "WorldEnd\n";
}

// The covered pixels, as the sum of alpha.
inline double coverage(const image::RenderedImage& im) {
  double s = 0;
  for (size_t i = 3; i < im.rgba.size(); i += 4) s += im.rgba[i];
  return s;
}

// Alpha at the pixel over the world point (x, y) of the 400-pixel picture.
inline float alphaAt(const image::RenderedImage& im, float x, float y) {
  return testing::pixel(im, int(200 + x * 100), int(200 - y * 100), 3);
}

using testing::allFinite;
using testing::expectSameForAnyThreadsAndBuckets;

}  // namespace ribfarm::render::solids
