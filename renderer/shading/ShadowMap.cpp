#include "renderer/shading/ShadowMap.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "renderer/core/SampleHash.h"

namespace ribfarm::shading {
namespace {

// v in [lo, hi]; NaN is lo.
float within(float v, float lo, float hi) { return v >= lo ? std::min(v, hi) : lo; }

uint64_t pointSeed(Vec3f P) {
  return core::mix64(std::bit_cast<uint32_t>(P.x) ^ core::mix64(std::bit_cast<uint32_t>(P.y) ^ core::mix64(std::bit_cast<uint32_t>(P.z))));
}

}  // namespace

ShadowMap::ShadowMap(const std::string& name, const rib::DiagnosticSink& sink, const rib::SourceLocation& where,
                     std::string_view shader) {
  auto refuse = [&](const std::string& why) {
    std::string message = "shader \"";
    message.append(shader).append("\": shadow map \"").append(name).append("\" ").append(why).append("; the light is unshadowed");
    rib::report(sink, where, "shadow", rib::ErrorCode::NoFile, rib::Severity::Warning, message);
  };
  std::string why;
  map_ = geometry::DepthMap::read(name, why);
  if (!map_) refuse(why);
}

float ShadowMap::filtered(Projected at, float halfX, float halfY, const ShadowFilter& f, uint64_t seed) const {
  if (!at.inFront || !std::isfinite(at.x) || !std::isfinite(at.y)) return 0;
  // A blur of 1 spreads the samples over the whole map; wider footprints add nothing.
  const float blur = within(f.blur, 0, 1);
  const float width = float(map_->width()), height = float(map_->height());
  halfX = std::min(halfX * within(f.swidth, 0, 1e4f) + blur * width / 2, width);
  halfY = std::min(halfY * within(f.twidth, 0, 1e4f) + blur * height / 2, height);
  const float bias = std::isfinite(f.bias) ? f.bias : 0;
  const uint32_t n = uint32_t(std::clamp(f.samples, 1, kMaxShadowSamples));
  int hidden = 0;
  for (uint32_t k = 0; k < n; ++k) {
    const uint64_t sampleSeed = core::mix64(seed + k);
    const float x = at.x + (2 * core::stratified1D(seed, sampleSeed, k, n, 0) - 1) * halfX;
    const float y = at.y + (2 * core::stratified1D(seed, sampleSeed, k, n, 1) - 1) * halfY;
    if (!(x >= 0 && y >= 0 && x < width && y < height)) continue;
    const float nearest = map_->texel(int(x), int(y));
    if (at.z - bias > nearest) ++hidden;
  }
  return float(hidden) / float(n);
}

float ShadowMap::occlusion(Vec3f P, const ShadowFilter& f) const {
  if (!*this) return 0;
  return filtered(map_->project(P), 0.5f, 0.5f, f, pointSeed(P));
}

float ShadowMap::occlusion(const std::array<Vec3f, 4>& P, const ShadowFilter& f) const {
  if (!*this) return 0;
  float x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  Projected centre{0, 0, 0, true};
  for (const Vec3f& p : P) {
    const Projected q = map_->project(p);
    if (!q.inFront) return 0;  // a corner behind the map's camera: the quadrilateral projects onto no footprint
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
    centre.z += q.z / 4;
  }
  centre.x = (x0 + x1) / 2;
  centre.y = (y0 + y1) / 2;
  return filtered(centre, std::max(0.5f, (x1 - x0) / 2), std::max(0.5f, (y1 - y0) / 2), f, pointSeed(P[0]) ^ pointSeed(P[2]));
}

}  // namespace ribfarm::shading
