#pragma once
// Primary rays from raster positions, for the projections of RISpec 3.2: perspective (fov),
// orthographic, with ScreenWindow, Format, Clipping and DepthOfField. Camera space is
// RenderMan's: left-handed, x right, y up, looking down +z.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "renderer/core/Vector.h"
#include "renderer/state/FrameScene.h"

namespace ribfarm::render {

using core::Vec3f;

struct Ray {
  Vec3f origin, direction;
  float tnear = 0, tfar = 0;
  // Embree's ray time: the fraction of the shutter interval, in [0,1]. The shading global
  // `time` is shutterOpen + time * (shutterClose - shutterOpen).
  float time = 0;
  float depthPerT = 1;  // camera-space z gained per unit of t (the camera is affine)
};

class Camera {
 public:
  // nullopt, with `error` set, when the world-to-camera transform is singular.
  static std::optional<Camera> fromScene(const state::FrameScene& scene, std::string* error);

  // The world-space ray through raster position (rx, ry); lensU/V in [0,1) for depth of field,
  // `time` in [0,1] over the shutter (the camera moves when the world-to-camera transform
  // was given in a motion block).
  Ray generate(float rx, float ry, float lensU, float lensV, float time = 0) const {
    return pinhole_ ? pinholeRay(rx, ry, time) : generateAny(rx, ry, lensU, lensV, time);
  }
  bool hasDepthOfField() const { return lensRadius_ > 0; }
  bool moving() const { return cameraToWorldSteps_.size() > 1; }

 private:
  // generate() for any camera, and inline for the commonest, a rigid perspective camera without
  // depth of field: the same operations on the same values, so the same bits.
  Ray generateAny(float rx, float ry, float lensU, float lensV, float time) const;
  Ray pinholeRay(float rx, float ry, float time) const {
    const float sx = left_ + rx * screenPerPixelX_, sy = top_ - ry * screenPerPixelY_;
    Ray ray;
    ray.origin = pinholeOrigin_;
    ray.direction = affineToWorld_->vector({sx * tanHalfFov_, sy * tanHalfFov_, 1});
    ray.time = time;
    ray.tnear = nearClip_;
    ray.tfar = std::min(farClip_, 1e30f);
    ray.depthPerT = 1;
    return ray;
  }

  state::Matrix4 cameraToWorld_;
  // cameraToWorld_ in float as origin and axes, when it is affine (every rigid camera): a
  // ray then costs a few multiply-adds instead of a double-precision homogeneous transform.
  struct AffineFrame {
    Vec3f origin, x, y, z;
    Vec3f point(Vec3f p) const { return origin + x * p.x + y * p.y + z * p.z; }
    Vec3f vector(Vec3f v) const { return x * v.x + y * v.y + z * v.z; }
  };
  std::optional<AffineFrame> affineToWorld_;
  bool pinhole_ = false;  // perspective, affine, no lens: pinholeRay()
  Vec3f pinholeOrigin_;   // affineToWorld_->point of the camera-space origin
  std::vector<state::Matrix4> cameraToWorldSteps_;  // per Embree time step when moving
  bool perspective_ = true;
  float tanHalfFov_ = 1;
  float left_ = -1, right_ = 1, bottom_ = -1, top_ = 1;  // screen window
  float screenPerPixelX_ = 1, screenPerPixelY_ = 1;  // screen units per raster pixel
  float nearClip_ = 0, farClip_ = 0;
  float lensRadius_ = 0, focalDistance_ = 0;
};

}  // namespace ribfarm::render
