#pragma once
// Ward's irradiance cache (Ward, Rubinstein and Clear 1988): values of a hemisphere integral
// (indirectdiffuse()'s irradiance, occlusion()'s hidden fraction) computed at a few points
// and interpolated between them where the estimated error is small. A record at Pi with unit
// normal Ni and validity radius Ri (the harmonic mean distance to what its rays hit) weighs
// w = 1 / (|P - Pi| / Ri + sqrt(1 - N.Ni)) at P, N; records with w > 1 / maxError are used,
// their weighted mean is the value. With gradients (Ward and Heckbert 1992), each record's
// value is first carried to P, N: Ei + (Ni x N).rotation + (P - Pi).translation, never below
// zero. Records are added between passes only, in an order fixed
// by the caller (IrradiancePrepass), and a lookup sums them in the order they were added, so
// the interpolated value depends on the records alone, never on which thread asked first.
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "renderer/core/Vector.h"
#include "renderer/shading/IrradianceGradients.h"

namespace ribfarm::shading {

using core::Vec3f;

struct IrradianceRecord {
  Vec3f P, N;    // N unit length
  Vec3f value;   // irradiance (occlusion in every channel)
  float radius;  // validity radius, > 0
  IrradianceGradients gradients{};
};

// The largest maxError a lookup honours: a record is then used within its radius.
inline constexpr float kLargestMaxError = 1;

class IrradianceCache {
 public:
  // Appends the records, in order (those without a finite point or a positive radius are
  // dropped, gradients that are not finite are zeroed); not to be called while lookups run.
  void add(std::span<const IrradianceRecord> records);
  // The weighted mean of the records valid at P with unit normal N for maxError (clamped to
  // (0, kLargestMaxError]), each carried to P, N by its gradients when `gradients`; nullopt
  // where none is (or maxError is not positive).
  std::optional<Vec3f> lookup(Vec3f P, Vec3f N, float maxError, bool gradients = true) const;
  size_t size() const { return records_.size(); }
  std::span<const IrradianceRecord> records() const { return records_; }

 private:
  // Records by grid level: level k has cells 2^k wide, and a record is listed in the cells of
  // the level whose cells are at least its radius wide that its sphere of validity reaches
  // (at most eight), so a lookup reads one cell per level.
  struct Level {
    float cell;
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells;
  };
  static uint64_t cellKey(int64_t x, int64_t y, int64_t z);
  std::vector<IrradianceRecord> records_;
  std::vector<Level> levels_;  // in ascending cell size
  Level& levelFor(float radius);
};

}  // namespace ribfarm::shading
