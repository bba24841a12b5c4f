#pragma once
// A depth or shadow map a light shader's shadow() reads (geometry/DepthMap.h), with
// percentage-closer filtering over it. OIIO's TextureSystem::shadow() answers "unshadowed" for
// every point, so the lookup is done here, over the map's pixels read once when the shader is
// bound.
#include <array>
#include <optional>
#include <string>

#include "renderer/core/Vector.h"
#include "renderer/geometry/DepthMap.h"
#include "renderer/rib/Diagnostics.h"

namespace ribfarm::shading {

using core::Vec3f;

// shadow()'s optional parameters (RISpec 3.2 section 15.6.3).
struct ShadowFilter {
  int samples = 16;           // depth comparisons averaged (at least one, at most kMaxShadowSamples)
  float blur = 0;             // added to the footprint, as a fraction of the map
  float swidth = 1, twidth = 1;  // the footprint's scale ("width" sets both)
  float bias = 0.01f;         // camera-space depth a point must lie behind the map to be shadowed
};

inline constexpr int kMaxShadowSamples = 1024;

class ShadowMap {
 public:
  ShadowMap() = default;
  // Reads `name`; a file that is missing, unreadable, not a depth map (no camera matrices) or
  // of another aspect than its matrices say is reported (through `sink`, at `where`, naming
  // the shader) and then shadows nothing.
  ShadowMap(const std::string& name, const rib::DiagnosticSink& sink, const rib::SourceLocation& where,
            std::string_view shader);

  explicit operator bool() const { return map_.has_value(); }
  // The fraction in [0, 1] of world point P's filter footprint that the map's surfaces hide
  // from its camera: a footprint of one texel scaled by the filter's widths, blur added; 0 for
  // a point behind the camera, and each sample outside the map sees no surface. The samples'
  // jitter is a hash of P, so the same point gets the same answer on any thread or host.
  float occlusion(Vec3f P, const ShadowFilter& f) const;
  // The same over the quadrilateral P0..P3, whose projection is the footprint.
  float occlusion(const std::array<Vec3f, 4>& P, const ShadowFilter& f) const;

 private:
  using Projected = geometry::DepthMap::Projected;
  float filtered(Projected at, float halfX, float halfY, const ShadowFilter& f, uint64_t seed) const;

  std::optional<geometry::DepthMap> map_;
};

}  // namespace ribfarm::shading
