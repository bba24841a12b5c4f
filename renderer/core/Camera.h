#pragma once
// Primary rays from raster positions, for the projections of RISpec 3.2: perspective (fov),
// orthographic, with ScreenWindow, Format, Clipping and DepthOfField. Camera space is
// RenderMan's: left-handed, x right, y up, looking down +z.
#include <optional>
#include <string>

#include "FrameScene.h"
#include "Vector.h"

namespace ribfarm::render {

struct Ray {
  Vec3f origin, direction;
  float tnear = 0, tfar = 0;
  float time = 0;
  float depthPerT = 1;  // camera-space z gained per unit of t (the camera is affine)
};

class Camera {
 public:
  // nullopt, with `error` set, when the world-to-camera transform is singular.
  static std::optional<Camera> fromScene(const state::FrameScene& scene, std::string* error);

  // The world-space ray through raster position (rx, ry); lensU/V in [0,1) for depth of field.
  Ray generate(float rx, float ry, float lensU, float lensV) const;
  bool hasDepthOfField() const { return lensRadius_ > 0; }

 private:
  state::Matrix4 cameraToWorld_, worldToCamera_;
  bool perspective_ = true;
  float tanHalfFov_ = 1;
  float left_ = -1, right_ = 1, bottom_ = -1, top_ = 1;  // screen window
  int xres_ = 1, yres_ = 1;
  float nearClip_ = 0, farClip_ = 0;
  float lensRadius_ = 0, focalDistance_ = 0;
};

}  // namespace ribfarm::render
