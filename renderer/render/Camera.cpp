#include "renderer/render/Camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "renderer/geometry/MotionSteps.h"
#include "renderer/geometry/VectorTransforms.h"

namespace ribfarm::render {

using geometry::transformVector;

std::optional<Camera> Camera::fromScene(const state::FrameScene& scene, std::string* error) {
  const state::Options& o = scene.options;
  Camera c;
  const state::TransformSamples& toCamera = scene.worldToCamera;
  std::vector<state::Matrix4> steps{toCamera.first()};
  if (toCamera.moving() && o.shutterClose > o.shutterOpen) {
    steps.clear();
    for (const geometry::MotionBlend& b : geometry::motionSteps(toCamera.times, o.shutterOpen, o.shutterClose))
      steps.push_back(geometry::blend(toCamera.matrices, b));
  }
  for (const state::Matrix4& m : steps) {
    auto inverse = m.inverse();
    if (!inverse) {
      if (error) *error = "the camera transform is singular";
      return std::nullopt;
    }
    c.cameraToWorldSteps_.push_back(*inverse);
  }
  c.cameraToWorld_ = c.cameraToWorldSteps_.front();
  if (c.cameraToWorldSteps_.size() == 1) c.cameraToWorldSteps_.clear();
  const state::Matrix4& m = c.cameraToWorld_;  // row vectors: the projective column is 3, 7, 11, 15
  if (!c.moving() && m(0, 3) == 0 && m(1, 3) == 0 && m(2, 3) == 0 && m(3, 3) == 1)
    c.affineToWorld_ = AffineFrame{geometry::transformPoint(m, {0, 0, 0}), transformVector(m, {1, 0, 0}), transformVector(m, {0, 1, 0}),
                                   transformVector(m, {0, 0, 1})};
  c.perspective_ = o.projection.name == "perspective";
  float fov = 90;
  for (const auto& p : o.projection.params)
    if (p.name == "fov" && p.floats() && !p.floats()->empty()) fov = (*p.floats())[0];
  c.tanHalfFov_ = std::tan(fov * 0.5f * std::numbers::pi_v<float> / 180);
  auto w = o.effectiveScreenWindow();
  c.left_ = w[0];
  c.right_ = w[1];
  c.bottom_ = w[2];
  c.top_ = w[3];
  c.screenPerPixelX_ = (c.right_ - c.left_) / float(o.xResolution);
  c.screenPerPixelY_ = (c.top_ - c.bottom_) / float(o.yResolution);
  c.nearClip_ = o.nearClip;
  c.farClip_ = o.farClip;
  if (c.perspective_ && std::isfinite(o.fStop) && o.fStop > 0 && o.focalLength > 0 && o.focalDistance > 0) {
    c.lensRadius_ = 0.5f * o.focalLength / o.fStop;
    c.focalDistance_ = o.focalDistance;
  }
  c.pinhole_ = c.perspective_ && c.affineToWorld_ && !(c.lensRadius_ > 0);
  if (c.affineToWorld_) c.pinholeOrigin_ = c.affineToWorld_->point({0, 0, 0});
  return c;
}

Ray Camera::generateAny(float rx, float ry, float lensU, float lensV, float time) const {
  // Raster to screen: y runs down the image and up the screen.
  float sx = left_ + rx * screenPerPixelX_;
  float sy = top_ - ry * screenPerPixelY_;
  Vec3f origin, direction;
  if (perspective_) {
    direction = {sx * tanHalfFov_, sy * tanHalfFov_, 1};
    if (lensRadius_ > 0) {
      // Thin lens: every ray through the lens point meets the pinhole ray on the focal plane.
      Vec3f focus = direction * focalDistance_;
      float r = lensRadius_ * std::sqrt(lensU), phi = 2 * std::numbers::pi_v<float> * lensV;
      origin = {r * std::cos(phi), r * std::sin(phi), 0};
      direction = focus - origin;
    }
  } else {
    origin = {sx, sy, 0};
    direction = {0, 0, 1};
  }
  // Clipping is along camera z: scale the near/far planes into distances along this ray.
  float dz = direction.z;
  Ray ray;
  if (affineToWorld_) {
    ray.origin = affineToWorld_->point(origin);
    ray.direction = affineToWorld_->vector(direction);
  } else {
    const state::Matrix4 toWorld = moving() ? geometry::interpolateSteps(cameraToWorldSteps_, time) : cameraToWorld_;
    ray.origin = geometry::transformPoint(toWorld, origin);
    ray.direction = transformVector(toWorld, direction);
  }
  ray.time = time;
  if (dz == 1) {  // every ray but those of a lens: the planes are the distances (x / 1 is x)
    ray.tnear = nearClip_;
    ray.tfar = std::min(farClip_, 1e30f);
  } else {
    ray.tnear = nearClip_ / dz;
    ray.tfar = std::min(farClip_ / dz, 1e30f);
  }
  ray.depthPerT = dz;  // the origin lies on the z = 0 plane of camera space
  return ray;
}

}  // namespace ribfarm::render
