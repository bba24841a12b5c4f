#pragma once
// A depth map file (a "zfile" or "shadow" display, or MakeShadow's output): the camera depth of
// the nearest surface per texel and the matrices of the camera that rendered it
// ("worldtocamera", "worldtoscreen"), read whole once. Shadow lookups (shading/ShadowMap.h)
// and Blobby's repelling ground planes (BlobbyField.h) read it.
#include <optional>
#include <string>
#include <vector>

#include "renderer/core/Vector.h"
#include "renderer/state/Transform.h"

namespace ribfarm::geometry {

using core::Vec3f;

class DepthMap {
 public:
  // World point P seen from the map's camera: texel coordinates (x right, y down, in texels)
  // and camera depth; inFront is false at or behind the camera.
  struct Projected {
    float x = 0, y = 0, z = 0;
    bool inFront = false;
  };

  // The map in `name`, or nullopt with `why` saying why not: missing or unreadable, not a depth
  // map (no camera matrices), a singular camera matrix, or of another aspect than its matrices
  // say. A NaN texel reads as no surface (infinitely far).
  static std::optional<DepthMap> read(const std::string& name, std::string& why);

  Projected project(Vec3f P) const;
  int width() const { return width_; }
  int height() const { return height_; }
  // The depth at texel (x, y), which must be within the map.
  float texel(int x, int y) const { return depth_[size_t(y) * size_t(width_) + size_t(x)]; }
  // The depth at texel coordinates (x, y) interpolated between the four nearest texels' centres
  // (clamped at the map's edges); nullopt outside the map. Where a neighbour records no surface
  // the nearest texel's depth is the answer, so a silhouette is not smeared to infinity.
  std::optional<float> interpolated(float x, float y) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<float> depth_;  // row by row, top row first
  state::Matrix4 worldToCamera_, worldToScreen_;
};

}  // namespace ribfarm::geometry
