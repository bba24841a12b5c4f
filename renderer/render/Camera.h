#pragma once
// Primary rays from raster positions, for the projections of RISpec 3.2: perspective (fov),
// orthographic, with ScreenWindow, Format, Clipping and DepthOfField. Camera space is
// RenderMan's: left-handed, x right, y up, looking down +z.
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
  Ray generate(float rx, float ry, float lensU, float lensV, float time = 0) const;
  bool hasDepthOfField() const { return lensRadius_ > 0; }
  bool moving() const { return cameraToWorldSteps_.size() > 1; }

 private:
  state::Matrix4 cameraToWorld_;
  // cameraToWorld_ in float as origin and axes, when it is affine (every rigid camera): a
  // ray then costs a few multiply-adds instead of a double-precision homogeneous transform.
  struct AffineFrame {
    Vec3f origin, x, y, z;
    Vec3f point(Vec3f p) const { return origin + x * p.x + y * p.y + z * p.z; }
    Vec3f vector(Vec3f v) const { return x * v.x + y * v.y + z * v.z; }
  };
  std::optional<AffineFrame> affineToWorld_;
  std::vector<state::Matrix4> cameraToWorldSteps_;  // per Embree time step when moving
  bool perspective_ = true;
  float tanHalfFov_ = 1;
  float left_ = -1, right_ = 1, bottom_ = -1, top_ = 1;  // screen window
  float screenPerPixelX_ = 1, screenPerPixelY_ = 1;  // screen units per raster pixel
  float nearClip_ = 0, farClip_ = 0;
  float lensRadius_ = 0, focalDistance_ = 0;
};

}  // namespace ribfarm::render
