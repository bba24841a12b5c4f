#include "renderer/geometry/DepthMap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "renderer/imageio/ImageModule.h"

namespace ribfarm::geometry {
namespace {

std::optional<state::Matrix4> matrixAttribute(const imageio::ImageHeader& header, const char* name) {
  const imageio::Matrix44* m = header.matrix(name);
  if (!m) return std::nullopt;
  const float* f = m->data();
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(f[i])) return std::nullopt;
  return state::Matrix4::fromFloats(f);
}

}  // namespace

std::optional<DepthMap> DepthMap::read(const std::string& name, std::string& why) {
  std::string reason;
  auto in = imageio::imageLibrary().open(name, reason);
  if (!in) {
    why = "cannot be read" + (reason.empty() ? std::string() : ": " + reason);
    return std::nullopt;
  }
  const imageio::ImageHeader& header = in->header();
  const imageio::ImageLayout& layout = header.layout;
  auto toCamera = matrixAttribute(header, "worldtocamera"), toScreen = matrixAttribute(header, "worldtoscreen");
  if (!toCamera || !toScreen) {
    why = "is not a depth map (it has no worldtocamera and worldtoscreen matrices)";
    return std::nullopt;
  }
  // The matrices say the aspect of the picture they project onto: the screen's x and y scales
  // (camera to [-1, 1]^2) stand as the picture's height to its width.
  auto fromCamera = toCamera->inverse();
  if (!fromCamera || layout.width <= 0 || layout.height <= 0) {
    why = "has a singular worldtocamera matrix";
    return std::nullopt;
  }
  const state::Matrix4 cameraToScreen = *fromCamera * *toScreen;
  const double sx = std::hypot(cameraToScreen(0, 0), cameraToScreen(0, 1)), sy = std::hypot(cameraToScreen(1, 0), cameraToScreen(1, 1));
  const double aspect = sx > 0 ? sy / sx : 0, picture = double(layout.width) / double(layout.height);
  if (!(std::fabs(aspect / picture - 1) < 0.01)) {
    char said[32];
    std::snprintf(said, sizeof said, "%.4g", aspect);
    why = "is " + std::to_string(layout.width) + "x" + std::to_string(layout.height) +
          " but its matrices project onto a picture of aspect " + said;
    return std::nullopt;
  }
  const int channel = layout.zChannel >= 0 ? layout.zChannel : 0;
  std::vector<float> depth(size_t(layout.width) * size_t(layout.height));
  reason = in->read(channel, channel + 1, imageio::PixelType::Float, depth.data());
  if (!reason.empty()) {
    why = "cannot be read: " + reason;
    return std::nullopt;
  }
  for (float& z : depth)
    if (std::isnan(z)) z = INFINITY;
  DepthMap map;
  map.width_ = layout.width;
  map.height_ = layout.height;
  map.depth_ = std::move(depth);
  map.worldToCamera_ = *toCamera;
  map.worldToScreen_ = *toScreen;
  return map;
}

DepthMap::Projected DepthMap::project(Vec3f P) const {
  const state::Point3 p{P.x, P.y, P.z};
  Projected out;
  out.z = float(worldToCamera_.transformPoint(p).z);
  out.inFront = out.z > 0 && worldToScreen_.homogeneousW(p) > 0;
  if (!out.inFront) return out;
  const state::Point3 s = worldToScreen_.transformPoint(p);
  out.x = float((s.x + 1) / 2 * width_);
  out.y = float((1 - s.y) / 2 * height_);
  return out;
}

std::optional<float> DepthMap::interpolated(float x, float y) const {
  if (!(x >= 0 && y >= 0 && x < float(width_) && y < float(height_))) return std::nullopt;
  const float fx = std::clamp(x - 0.5f, 0.f, float(width_ - 1)), fy = std::clamp(y - 0.5f, 0.f, float(height_ - 1));
  const int x0 = std::min(int(fx), width_ - 1), y0 = std::min(int(fy), height_ - 1);
  const int x1 = std::min(x0 + 1, width_ - 1), y1 = std::min(y0 + 1, height_ - 1);
  const float a = fx - float(x0), b = fy - float(y0);
  const float d00 = texel(x0, y0), d10 = texel(x1, y0), d01 = texel(x0, y1), d11 = texel(x1, y1);
  if (!std::isfinite(d00 + d10 + d01 + d11)) return texel(int(x), int(y));
  return (d00 * (1 - a) + d10 * a) * (1 - b) + (d01 * (1 - a) + d11 * a) * b;
}

}  // namespace ribfarm::geometry
