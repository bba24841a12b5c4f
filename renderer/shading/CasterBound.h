#pragma once
// The world-space box around every shadow-casting primitive of a frame, from each primitive's
// object-space bound (its control points, or a quadric's extent) through its transforms. A
// shadow ray that misses the box cannot be blocked: a sky sample above every caster, lit from
// above the horizon, needs no ray at all.
#include <array>

#include "FrameScene.h"
#include "Vector.h"

namespace ribfarm::shading {

struct CasterBox {
  std::array<float, 3> lo, hi;  // empty (lo > hi) when nothing casts; infinite when a caster's extent is unknown

  // Whether the segment from P along unit `dir` up to `tmax` misses the box.
  bool missedBy(render::Vec3f P, render::Vec3f dir, float tmax) const;
};

CasterBox shadowCasterBox(const state::FrameScene& frame);

}  // namespace ribfarm::shading
