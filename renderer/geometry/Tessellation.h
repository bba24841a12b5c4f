#pragma once
// How finely curved surfaces (patches, NuPatch) are cut into triangles. With a camera, the
// number of segments follows the surface's size on the image: its control points' bounds are
// projected to raster space and each segment spans at most kPixelsPerSegment pixels there
// (silhouette chords then deviate from the curve by a small fraction of a pixel); surfaces
// reaching behind the eye get the most segments. Without a camera (tools, tests) a fixed rate.
// A surface diced for displacement (diced()) is cut finer: segments of about the shading
// rate's side, up to kMaxDicedSide segments across the whole surface.
#include <memory>
#include <optional>
#include <span>

#include "renderer/core/Vector.h"
#include "renderer/geometry/SegmentPlan.h"
#include "renderer/state/Transform.h"

namespace ribfarm::geometry {

using core::Vec3f;

class Tessellation {
 public:
  static constexpr int kFixedSegments = 16;  // per patch or knot span, without a camera
  static constexpr float kPixelsPerSegment = 4;
  static constexpr int kMinSegments = 4, kMaxSegments = 64;
  static constexpr int kMaxDicedSide = 1024;

  Tessellation() = default;
  // worldToRaster: the frame's camera; nearZ: camera-space depth below which a point counts as
  // at the eye.
  Tessellation(const state::Matrix4& worldToCamera, const state::Matrix4& cameraToRaster, float nearZ)
      : worldToCamera_(worldToCamera), cameraToRaster_(cameraToRaster), nearZ_(nearZ), camera_(true) {}

  // The same camera for a primitive placed by objectToWorld.
  Tessellation placed(const state::Matrix4& objectToWorld) const {
    Tessellation t = *this;
    t.objectToWorld_ = objectToWorld;
    return t;
  }

  // The same camera cutting segments of `pixelsPerSegment` pixels (clamped to [0.25, 64]), as
  // many as kMaxDicedSide over all pieces.
  Tessellation diced(float pixelsPerSegment) const;

  bool hasCamera() const { return camera_; }
  // Where an object-space point lands in raster space (z: camera depth); nullopt without a
  // camera or at or behind the eye.
  std::optional<Vec3f> raster(Vec3f objectPoint) const;
  // The length on the image of the polyline through `objectPoints`, counting only its pieces
  // whose ends are both in front of the eye (0 without a camera).
  float rasterLength(std::span<const Vec3f> objectPoints) const;
  // Segments for each of `pieces` pieces (patches, knot spans) along the longest image
  // extent of `objectPoints`.
  int segments(std::span<const Vec3f> objectPoints, int pieces) const;

  // The same camera dicing by `plan` (SegmentPlan.h): what every count the dicers choose goes
  // through, so that a deforming primitive's samples are cut alike.
  Tessellation planned(std::shared_ptr<SegmentPlan> plan) const {
    Tessellation t = *this;
    t.plan_ = std::move(plan);
    return t;
  }
  // The segment count to cut where `measured` was measured: the plan's, or `measured`.
  int chosen(int measured) const { return plan_ ? plan_->choose(measured) : measured; }
  // A later motion sample is diced from here on.
  void replayPlan() const {
    if (plan_) plan_->replay();
  }

  const state::Matrix4& worldToCamera() const { return worldToCamera_; }
  // The placed primitive's object to world (identity unless placed()).
  const state::Matrix4& objectToWorld() const { return objectToWorld_; }

 private:
  state::Matrix4 worldToCamera_, cameraToRaster_, objectToWorld_;
  float nearZ_ = 0;
  float pixelsPerSegment_ = kPixelsPerSegment;
  bool camera_ = false, diced_ = false;
  std::shared_ptr<SegmentPlan> plan_;

  int measuredSegments(std::span<const Vec3f> objectPoints, int pieces) const;
};

}  // namespace ribfarm::geometry
