#pragma once
// One quadric in its own Embree scene, cast at with rtcIntersect1 and rtcOccluded1.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "renderer/geometry/Shape.h"

namespace ribfarm::render::test {

using core::Vec3f;

inline rib::Request quadric(rib::RequestId id, std::vector<rib::Arg> args, rib::ParamList params = {}) {
  rib::Request r;
  r.id = id;
  r.args = std::move(args);
  r.params = std::move(params);
  return r;
}

inline rib::Parameter variable(const std::string& name, rib::StorageClass c, rib::ValueType type,
                               rib::FloatArray values) {
  rib::Parameter p;
  p.name = name;
  p.token = name;
  p.decl.storageClass = c;
  p.decl.type = type;
  p.value = std::move(values);
  return p;
}

struct Hit {
  float t = 0;
  RTCHit raw{};
  geometry::SurfaceHit surface;
};

class QuadricScene {
 public:
  explicit QuadricScene(const rib::Request& request, const state::Matrix4& toScene = {},
                        const state::Attributes& attributes = {}, RTCSceneFlags flags = RTC_SCENE_FLAG_NONE)
      : device_(rtcNewDevice(nullptr)), scene_(rtcNewScene(device_)) {
    rtcSetSceneFlags(scene_, flags);
    shape_ = geometry::makeQuadric(request, attributes, [this](const rib::Diagnostic& d) { diagnostics.push_back(d); });
    if (shape_) id = shape_->attach(device_, scene_, toScene);
    rtcCommitScene(scene_);
  }
  ~QuadricScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  QuadricScene(const QuadricScene&) = delete;
  QuadricScene& operator=(const QuadricScene&) = delete;

  std::optional<Hit> cast(Vec3f org, Vec3f dir, float tnear = 0,
                          float tfar = std::numeric_limits<float>::infinity(), bool wantVariables = false) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.filter = filter;
    RTCRayHit rh{};
    rh.ray = ray(org, dir, tnear, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    Hit h;
    h.t = rh.ray.tfar;
    h.raw = rh.hit;
    geometry::HitRecord record = geometry::hitRecord(rh, org, dir);
    shape_->surface(record, h.surface, geometry::kNeedsGeometry | (wantVariables ? geometry::kNeedsVariables : 0));
    return h;
  }

  bool occluded(Vec3f org, Vec3f dir, float tnear = 0, float tfar = std::numeric_limits<float>::infinity()) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.filter = filter;
    RTCRay r = ray(org, dir, tnear, tfar);
    rtcOccluded1(scene_, &context, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
  }

  // The surface at given parameters, as surface() reports it.
  geometry::SurfaceHit at(float u, float v) const {
    geometry::HitRecord record;
    record.u = u;
    record.v = v;
    geometry::SurfaceHit s;
    shape_->surface(record, s, geometry::kNeedsGeometry);
    return s;
  }

  RTCScene scene() const { return scene_; }

  unsigned id = RTC_INVALID_GEOMETRY_ID;
  std::vector<rib::Diagnostic> diagnostics;
  // A context filter for cast and occluded (needs RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION).
  RTCFilterFunctionN filter = nullptr;

 private:
  static RTCRay ray(Vec3f org, Vec3f dir, float tnear, float tfar) {
    RTCRay r{};
    r.org_x = org.x;
    r.org_y = org.y;
    r.org_z = org.z;
    r.dir_x = dir.x;
    r.dir_y = dir.y;
    r.dir_z = dir.z;
    r.tnear = tnear;
    r.tfar = tfar;
    r.mask = 0xffffffffu;
    return r;
  }

  RTCDevice device_;
  RTCScene scene_;
  std::unique_ptr<geometry::Shape> shape_;
};

}  // namespace ribfarm::render::test
