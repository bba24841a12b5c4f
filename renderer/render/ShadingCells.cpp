#include "renderer/render/ShadingCells.h"

#include <algorithm>
#include <cmath>

namespace ribfarm::render {

namespace {

constexpr int kMaxLevel = 16;  // 65536 cells along a triangle's edge

uint64_t keyHash(const CellKey& k) {
  uint64_t h = core::mix64((uint64_t(k.geomID) << 32 | k.primID) ^ 0x5ca1ab1e0ddba11ull);
  h = core::mix64(h ^ (uint64_t(k.i) << 32 | k.j));
  return core::mix64(h ^ (uint64_t(k.levelU) << 16 | uint64_t(k.levelV) << 1 | uint64_t(k.corner)));
}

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

size_t CellKeyHash::operator()(const CellKey& k) const { return size_t(keyHash(k)); }

CellLevels cellLevels(Vec3f e1, Vec3f e2, Vec3f P, Vec3f eye, float pixelSize, float rate) {
  const Vec3f view = P - eye;
  const float distance = length(view);
  if (!(distance > 0) || !(pixelSize > 0)) return {};
  const Vec3f d = view / distance;
  const float side = std::sqrt(std::fmax(rate, 1e-4f));  // a cell's side in pixels
  // 2^level cells along an edge whose length across the ray is `pixels`: a cell's side spans
  // sqrt(rate) pixels within a factor sqrt(2) (the level rounded to the nearest).
  auto level = [&](Vec3f e) {
    const float cells = length(e - d * dot(e, d)) / (pixelSize * distance) / side;
    return cells > 1 ? std::min(kMaxLevel, int(std::lround(std::log2(cells)))) : 0;  // NaN too: one cell
  };
  return {level(e1), level(e2)};
}

CellPosition cellPosition(float b1, float b2, CellLevels levels) {
  const uint32_t nu = 1u << levels.u, nv = 1u << levels.v;
  const float x = std::clamp(b1, 0.f, 1.f) * float(nu), y = std::clamp(b2, 0.f, 1.f) * float(nv);
  const uint32_t i = std::min(nu - 1, uint32_t(x)), j = std::min(nv - 1, uint32_t(y));
  return {i, j, std::clamp(x - float(i), 0.f, 1.f), std::clamp(y - float(j), 0.f, 1.f)};
}

Barycentrics canonicalPoint(const CellKey& key) {
  const float offset = key.corner ? 0.f : 0.5f;
  float b1 = (float(key.i) + offset) / float(1u << key.levelU), b2 = (float(key.j) + offset) / float(1u << key.levelV);
  if (const float over = b1 + b2 - 1; over > 0) {  // beyond the edge b1 + b2 = 1: onto it
    b1 = std::fmax(0.f, b1 - over / 2);
    b2 = std::fmax(0.f, 1 - b1);
  }
  return {b1, b2};
}

core::SampleKey cellSampleKey(int frame, const CellKey& key) {
  const uint64_t h = keyHash(key);
  // A pixel far outside any image, so that no camera sample has the same key.
  return {frame, int32_t(uint32_t(h >> 32) | 0x40000000u), int32_t(uint32_t(h)), 0xffffffffu};
}

}  // namespace ribfarm::render
