#include "renderer/render/SolidGeometry.h"

#include <cmath>
#include <limits>

namespace ribfarm::render {

using Operation = state::Solid::Operation;

SolidGeometry::SolidGeometry(RTCScene leaves, std::vector<Node> nodes, int root, int leafCount)
    : leaves_(leaves), nodes_(std::move(nodes)), root_(root), leafCount_(leafCount) {}

SolidGeometry::~SolidGeometry() {
  if (leaves_) rtcReleaseScene(leaves_);
}

void SolidGeometry::addSurface(unsigned geomID, int leaf) {
  if (leafOfSurface_.size() <= geomID) leafOfSurface_.resize(geomID + 1, -1);
  leafOfSurface_[geomID] = leaf;
}

unsigned SolidGeometry::attach(RTCDevice device, RTCScene scene) {
  // Crossings are counted: the leaves' triangles must not let a ray slip between them.
  rtcSetSceneFlags(leaves_, RTCSceneFlags(rtcGetSceneFlags(leaves_) | RTC_SCENE_FLAG_ROBUST));
  rtcCommitScene(leaves_);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, 1);
  rtcSetGeometryUserData(geom, this);
  rtcSetGeometryBoundsFunction(geom, &SolidGeometry::bounds, this);
  rtcSetGeometryIntersectFunction(geom, &SolidGeometry::intersect);
  rtcSetGeometryOccludedFunction(geom, &SolidGeometry::occluded);
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  return id;
}

bool SolidGeometry::inside(int node, const std::vector<uint8_t>& leafInside) const {
  const Node& n = nodes_[size_t(node)];
  switch (n.operation) {
    case Operation::Primitive: return n.leaf >= 0 && leafInside[size_t(n.leaf)];
    case Operation::Union:
      for (int c : n.children)
        if (inside(c, leafInside)) return true;
      return false;
    case Operation::Intersection:
      for (int c : n.children)
        if (!inside(c, leafInside)) return false;
      return !n.children.empty();
    case Operation::Difference:
      if (n.children.empty() || !inside(n.children.front(), leafInside)) return false;
      for (size_t k = 1; k < n.children.size(); ++k)
        if (inside(n.children[k], leafInside)) return false;
      return true;
  }
  return false;
}

void SolidGeometry::bounds(const RTCBoundsFunctionArguments* args) {
  const auto* self = static_cast<const SolidGeometry*>(args->geometryUserPtr);
  RTCBounds b;
  rtcGetSceneBounds(self->leaves_, &b);
  *args->bounds_o = b;
}

bool SolidGeometry::firstCrossing(const RTCRay& ray, RTCHit& hit, float& t) const {
  struct Crossing {
    float t;
    RTCHit hit;
  };
  thread_local std::vector<Crossing> crossings;
  thread_local std::vector<uint8_t> leafInside;
  crossings.clear();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  float tnear = ray.tnear;
  // Every crossing from the ray's start to its end: the ones past tfar give the parities.
  while (int(crossings.size()) < kMaxCrossings) {
    RTCRayHit rh;
    rh.ray = ray;
    rh.ray.tnear = tnear;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(leaves_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || rh.hit.geomID >= leafOfSurface_.size()) break;
    crossings.push_back({rh.ray.tfar, rh.hit});
    tnear = rh.ray.tfar + std::fmax(1e-5f * rh.ray.tfar, 1e-6f);
    if (!std::isfinite(tnear)) break;
  }
  if (crossings.empty() || !(crossings.front().t < ray.tfar)) return false;
  leafInside.assign(size_t(leafCount_), 0);
  for (const Crossing& c : crossings) leafInside[size_t(leafOfSurface_[c.hit.geomID])] ^= 1;
  bool was = inside(root_, leafInside);
  for (const Crossing& c : crossings) {
    if (!(c.t < ray.tfar)) return false;
    uint8_t& leaf = leafInside[size_t(leafOfSurface_[c.hit.geomID])];
    leaf ^= 1;
    const bool now = inside(root_, leafInside);
    if (now == was) continue;
    hit = c.hit;
    // The leaf surface's normal points out of its leaf; out of the solid is the other way
    // where entering the solid means leaving the leaf.
    if (bool(leaf) != now) hit.primID |= kInvertedHit;
    t = c.t;
    return true;
  }
  return false;
}

void SolidGeometry::intersect(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  const auto* self = static_cast<const SolidGeometry*>(args->geometryUserPtr);
  auto* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
  if (!(rh->ray.mask & self->mask_)) return;
  RTCHit hit;
  float t = 0;
  if (!self->firstCrossing(rh->ray, hit, t)) return;
  rh->ray.tfar = t;
  rh->hit = hit;
  rh->hit.instID[0] = args->geomID;  // the integrator finds the leaf's shading through the solid
}

void SolidGeometry::occluded(const RTCOccludedFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  const auto* self = static_cast<const SolidGeometry*>(args->geometryUserPtr);
  auto* ray = reinterpret_cast<RTCRay*>(args->ray);
  if (!(ray->mask & self->mask_)) return;
  RTCHit hit;
  float t = 0;
  if (self->firstCrossing(*ray, hit, t)) ray->tfar = -std::numeric_limits<float>::infinity();
}

}  // namespace ribfarm::render
