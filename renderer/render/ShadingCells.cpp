#include "renderer/render/ShadingCells.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace ribfarm::render {

namespace {

// A sample's normal within about 25 degrees of the cell's: a crease (a box's edge, a fold) is
// not smoothed over.
constexpr float kSameNormal = 0.9f;
// The surface's cosine with the ray under which a cell's hit is not shared: grazing, its depth
// spreads over a long way within the cell.
constexpr float kGrazing = 0.05f;

// The grid's origin on the raster: off the pixel grid's lines and centres, where edges of
// meshes laid out on screen fall, and a ray along an edge may miss both triangles.
constexpr float kGridX = 0.0123f, kGridY = 0.0071f;

Vec3f rayDirection(const RTCRayHit& rh) { return {rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z}; }

}  // namespace

bool shadingReuseOption(const state::Options& o) {
  auto it = o.options.find("render");
  if (it == o.options.end()) return true;
  for (const rib::Parameter& p : it->second) {
    if (p.name != "shadingreuse") continue;
    if (const auto* f = p.floats(); f && !f->empty()) return f->front() != 0;
    if (const auto* n = p.ints(); n && !n->empty()) return n->front() != 0;
  }
  return true;
}

float cellRate(float shadingRate) {
  return std::isnan(shadingRate) ? 1.f : std::clamp(shadingRate, 0.f, kMaxCellRate);
}

size_t CellKeyHash::operator()(const CellKey& k) const {
  const uint64_t rate = std::bit_cast<uint32_t>(k.rate), cell = uint64_t(uint32_t(k.x)) << 32 | uint32_t(k.y);
  return size_t(core::mix64(cell ^ core::mix64(rate << 9 | uint64_t(k.layer) << 1 | uint64_t(k.corner))));
}

CellPosition cellPosition(float rx, float ry, float rate) {
  const float side = std::sqrt(rate), u = (rx - kGridX) / side, v = (ry - kGridY) / side;
  const float x = std::floor(u), y = std::floor(v);
  return {int32_t(x), int32_t(y), std::clamp(u - x, 0.f, 1.f), std::clamp(v - y, 0.f, 1.f)};
}

RasterPoint cellRaster(const CellKey& key) {
  const float side = std::sqrt(key.rate), offset = key.corner ? 0.f : 0.5f;
  return {kGridX + (float(key.x) + offset) * side, kGridY + (float(key.y) + offset) * side};
}

core::SampleKey cellSampleKey(int frame, const CellKey& key) {
  // A pixel far outside any image, so that no camera sample has the same key.
  const uint64_t h = CellKeyHash{}(key);
  return {frame, int32_t(uint32_t(h >> 32) | 0x40000000u), int32_t(uint32_t(h)), 0xffffffffu};
}

bool cellHit(const RTCRayHit& rh, Vec3f n, const ShadingReuse& reuse, float rate, CellHit& out) {
  const Vec3f d = rayDirection(rh);
  const float dLength = length(d), nLength = length(n);
  if (!(dLength > 0) || !(nLength > 0)) return false;
  const float cosine = dot(d, n) / (dLength * nLength);
  if (!(std::fabs(cosine) >= kGrazing)) return false;
  out.instID = rh.hit.instID[0];
  out.geomID = rh.hit.geomID;
  out.distance = rh.ray.tfar * dLength;
  out.Ng = n / nLength;
  out.facing = cosine < 0;
  // Across a cell of a plane seen at this angle, the distance varies by at most its
  // half-diagonal over the cosine; half as much again for a curved surface.
  const float pixel = reuse.pixelSize * (reuse.perspective ? out.distance : 1.f);
  out.tolerance = 1.5f * 0.71f * std::sqrt(rate) * pixel / std::fabs(cosine);
  return std::isfinite(out.tolerance);
}

bool sameSurface(const CellHit& cell, const RTCRayHit& rh, Vec3f n) {
  if (rh.hit.geomID != cell.geomID || rh.hit.instID[0] != cell.instID) return false;
  const Vec3f d = rayDirection(rh);
  const float dLength = length(d), nLength = length(n);
  if (!(nLength > 0) || (dot(d, n) < 0) != cell.facing) return false;
  return dot(n, cell.Ng) >= kSameNormal * nLength && std::fabs(rh.ray.tfar * dLength - cell.distance) <= cell.tolerance;
}

}  // namespace ribfarm::render
