#include "renderer/shading/IrradianceCache.h"

#include <algorithm>
#include <cmath>

namespace ribfarm::shading {

uint64_t IrradianceCache::cellKey(int64_t x, int64_t y, int64_t z) {
  // 21 bits a coordinate: cells this far apart share a key, which costs a weight test, never a
  // wrong value.
  constexpr uint64_t mask = (uint64_t{1} << 21) - 1;
  return (uint64_t(x) & mask) | (uint64_t(y) & mask) << 21 | (uint64_t(z) & mask) << 42;
}

IrradianceCache::Level& IrradianceCache::levelFor(float radius) {
  const float cell = std::exp2(std::ceil(std::log2(radius)));
  auto it = std::lower_bound(levels_.begin(), levels_.end(), cell, [](const Level& l, float c) { return l.cell < c; });
  if (it == levels_.end() || it->cell != cell) it = levels_.insert(it, Level{cell, {}});
  return *it;
}

void IrradianceCache::add(std::span<const IrradianceRecord> records) {
  const auto finite = [](Vec3f v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  for (IrradianceRecord r : records) {
    if (!(r.radius > 0) || !std::isfinite(r.radius) || !finite(r.P) || !finite(r.N) || !finite(r.value)) continue;
    for (size_t c = 0; c < 3; ++c) {
      if (!finite(r.gradients.rotation[c])) r.gradients.rotation[c] = {};
      if (!finite(r.gradients.translation[c])) r.gradients.translation[c] = {};
    }
    const auto index = uint32_t(records_.size());
    records_.push_back(r);
    Level& level = levelFor(r.radius);
    const float c = level.cell;
    const auto lo = [&](float v) { return int64_t(std::floor((v - r.radius) / c)); };
    const auto hi = [&](float v) { return int64_t(std::floor((v + r.radius) / c)); };
    for (int64_t z = lo(r.P.z); z <= hi(r.P.z); ++z)
      for (int64_t y = lo(r.P.y); y <= hi(r.P.y); ++y)
        for (int64_t x = lo(r.P.x); x <= hi(r.P.x); ++x) level.cells[cellKey(x, y, z)].push_back(index);
  }
}

std::optional<Vec3f> IrradianceCache::lookup(Vec3f P, Vec3f N, float maxError, bool gradients) const {
  if (!(maxError > 0) || records_.empty()) return std::nullopt;
  const float a = std::min(maxError, kLargestMaxError);
  Vec3f sum;
  double total = 0;
  for (const Level& level : levels_) {
    const float c = level.cell;
    auto it = level.cells.find(cellKey(int64_t(std::floor(P.x / c)), int64_t(std::floor(P.y / c)), int64_t(std::floor(P.z / c))));
    if (it == level.cells.end()) continue;
    for (uint32_t i : it->second) {
      const IrradianceRecord& r = records_[i];
      const Vec3f d = P - r.P;
      // A record in front of P (the surface bends towards it) sees what P does not.
      if (dot(d, r.N + N) < -0.1f * r.radius) continue;
      const float error = core::length(d) / r.radius + std::sqrt(std::max(0.f, 1 - dot(N, r.N)));
      if (!(error < a)) continue;
      const float w = 1 / std::max(error, 1e-6f);
      Vec3f value = r.value;
      if (gradients) {
        const Vec3f turn = core::cross(r.N, N);
        for (size_t c = 0; c < 3; ++c) {
          const float v = r.value[int(c)] + dot(turn, r.gradients.rotation[c]) + dot(d, r.gradients.translation[c]);
          (c == 0 ? value.x : c == 1 ? value.y : value.z) = std::isfinite(v) ? std::max(0.f, v) : r.value[int(c)];
        }
      }
      sum += value * w;
      total += w;
    }
  }
  if (!(total > 0)) return std::nullopt;
  return sum / float(total);
}

}  // namespace ribfarm::shading
