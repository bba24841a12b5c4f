#pragma once
// Polygon requests from RIB text and a real Embree scene to shoot rays at them.
#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/geometry/PolygonMesh.h"
#include "tests/support/render/ParsedRequest.h"

namespace ribfarm::render::testing {

using core::Vec3f;

// A mesh shape for `request`, failing the test when it is refused.
inline std::unique_ptr<geometry::PolygonMesh> makeMesh(const rib::Request& request, const state::Attributes& attributes = {}) {
  std::unique_ptr<geometry::Shape> shape = geometry::makePolygonMesh(request, attributes, [](const rib::Diagnostic& d) {
    ADD_FAILURE() << d.format();
  });
  EXPECT_TRUE(shape);
  return std::unique_ptr<geometry::PolygonMesh>(dynamic_cast<geometry::PolygonMesh*>(shape.release()));
}

// One Embree device and scene holding one shape. Embree's allocations are counted, so a test
// can report what the acceleration structure costs.
class MeshScene {
 public:
  MeshScene() : device_(rtcNewDevice(nullptr)), scene_(rtcNewScene(device_)) {
    rtcSetDeviceMemoryMonitorFunction(device_, &MeshScene::monitor, this);
  }
  ~MeshScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  MeshScene(const MeshScene&) = delete;
  MeshScene& operator=(const MeshScene&) = delete;

  // Attaches and commits; returns the geometry id.
  unsigned add(geometry::PolygonMesh& mesh, const state::Matrix4& toScene = {}) {
    mesh_ = &mesh;
    unsigned id = mesh.attach(device_, scene_, toScene);
    rtcCommitScene(scene_);
    return id;
  }

  // The completed hit of the ray, or nullopt for a miss.
  std::optional<geometry::SurfaceHit> cast(Vec3f origin, Vec3f direction, bool wantVariables = false) const {
    return castFor(origin, direction, geometry::kNeedsGeometry | (wantVariables ? geometry::kNeedsVariables : 0), geometry::SurfaceHit{});
  }
  // The hit completed with only `needs`, over `start` (so a test sees which fields were left alone).
  std::optional<geometry::SurfaceHit> castFor(Vec3f origin, Vec3f direction, geometry::SurfaceNeeds needs, geometry::SurfaceHit start) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
    rh.ray.dir_x = direction.x, rh.ray.dir_y = direction.y, rh.ray.dir_z = direction.z;
    rh.ray.tnear = 0;
    rh.ray.tfar = INFINITY;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    geometry::HitRecord hit = geometry::hitRecord(rh, origin, direction);
    mesh_->surface(hit, start, needs);
    return start;
  }
  // Straight down the z axis onto the plane z = 0 from above.
  std::optional<geometry::SurfaceHit> castDown(float x, float y) const { return cast({x, y, 5}, {0, 0, -1}); }

  long long embreeBytes() const { return embreeBytes_; }

 private:
  static bool monitor(void* self, ssize_t bytes, bool) {
    static_cast<MeshScene*>(self)->embreeBytes_ += bytes;
    return true;
  }

  RTCDevice device_;
  RTCScene scene_;
  geometry::PolygonMesh* mesh_ = nullptr;
  long long embreeBytes_ = 0;
};

inline void expectNear(Vec3f got, Vec3f want, float tolerance = 1e-5f) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_NEAR(got.z, want.z, tolerance);
}

}  // namespace ribfarm::render::testing
