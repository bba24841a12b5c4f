#include "CasterBound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "FrameShading.h"

namespace ribfarm::shading {
namespace {

using Box = std::array<float, 6>;  // xmin xmax ymin ymax zmin zmax
constexpr float kInf = std::numeric_limits<float>::infinity();

float maxWidth(const rib::Request& r) {
  float w = 0;
  for (const char* name : {"width", "constantwidth"})
    if (const rib::Parameter* p = r.param(name); p && p->floats())
      for (float f : *p->floats()) w = std::max(w, f);
  return w;
}

// The object-space box of a primitive; nullopt when unknown.
std::optional<Box> objectBound(const rib::Request& r) {
  using rib::RequestId;
  auto quadric = [](float rx, float z0, float z1) { return Box{-rx, rx, -rx, rx, std::min(z0, z1), std::max(z0, z1)}; };
  switch (r.id) {
    case RequestId::Sphere: return quadric(std::fabs(r.f(0)), std::max(-std::fabs(r.f(0)), std::min(r.f(1), r.f(2))),
                                           std::min(std::fabs(r.f(0)), std::max(r.f(1), r.f(2))));
    case RequestId::Cone: return quadric(std::fabs(r.f(1)), 0, r.f(0));
    case RequestId::Cylinder: return quadric(std::fabs(r.f(0)), r.f(1), r.f(2));
    case RequestId::Paraboloid: return quadric(std::fabs(r.f(0)), r.f(1), r.f(2));
    case RequestId::Disk: return quadric(std::fabs(r.f(1)), r.f(0), r.f(0));
    case RequestId::Torus: {
      float outer = std::fabs(r.f(0)) + std::fabs(r.f(1));
      return quadric(outer, -std::fabs(r.f(1)), std::fabs(r.f(1)));
    }
    case RequestId::Hyperboloid: {
      const rib::FloatArray& p = r.fa(0);
      if (p.size() < 6) return std::nullopt;
      float radius = std::max(std::hypot(p[0], p[1]), std::hypot(p[3], p[4]));
      return quadric(radius, std::min(p[2], p[5]), std::max(p[2], p[5]));
    }
    default: break;
  }
  const rib::Parameter* P = r.param("P");
  int stride = 3;
  if (!P || !P->floats()) {
    P = r.param("Pw");
    stride = 4;
  }
  if (!P || !P->floats() || P->floats()->size() < size_t(stride)) return std::nullopt;
  Box b{kInf, -kInf, kInf, -kInf, kInf, -kInf};
  const rib::FloatArray& v = *P->floats();
  for (size_t k = 0; k + size_t(stride) <= v.size(); k += size_t(stride)) {
    float w = stride == 4 && v[k + 3] != 0 ? v[k + 3] : 1;
    for (int c = 0; c < 3; ++c) {
      b[size_t(2 * c)] = std::min(b[size_t(2 * c)], v[k + size_t(c)] / w);
      b[size_t(2 * c + 1)] = std::max(b[size_t(2 * c + 1)], v[k + size_t(c)] / w);
    }
  }
  float pad = maxWidth(r) / 2;
  for (int c = 0; c < 3; ++c) {
    b[size_t(2 * c)] -= pad;
    b[size_t(2 * c + 1)] += pad;
  }
  return b;
}

// Grows `into` by the box b placed by every matrix of toWorld (or to everything when b is unknown).
void include(CasterBox& into, const std::optional<Box>& b, const state::TransformSamples& toWorld) {
  for (const state::Matrix4& m : toWorld.matrices)
    for (int corner = 0; corner < 8; ++corner) {
      state::Point3 p = b ? m.transformPoint({(*b)[corner & 1], (*b)[2 + ((corner >> 1) & 1)], (*b)[4 + ((corner >> 2) & 1)]})
                          : state::Point3{};
      float q[3] = {float(p.x), float(p.y), float(p.z)};
      for (size_t c = 0; c < 3; ++c) {
        bool known = b && std::isfinite(q[c]);
        into.lo[c] = std::min(into.lo[c], known ? q[c] : -kInf);
        into.hi[c] = std::max(into.hi[c], known ? q[c] : kInf);
      }
    }
}

void includePrimitive(CasterBox& into, const rib::Request& request, const state::DeformationSamples& deformation,
                      const state::TransformSamples& toWorld) {
  include(into, objectBound(request), toWorld);
  for (const rib::Request& r : deformation.requests) include(into, objectBound(r), toWorld);
}

}  // namespace

bool CasterBox::missedBy(render::Vec3f P, render::Vec3f dir, float tmax) const {
  // Slabs: the parameter range inside each pair of planes, intersected.
  float t0 = 0, t1 = tmax;
  for (int c = 0; c < 3; ++c) {
    float o = P[c], d = dir[c];
    if (d == 0) {
      if (o < lo[size_t(c)] || o > hi[size_t(c)]) return true;
      continue;
    }
    float a = (lo[size_t(c)] - o) / d, b = (hi[size_t(c)] - o) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (!(t0 <= t1)) return true;  // NaN (an infinite slab met at 0 * inf) counts as a hit
  }
  return false;
}

CasterBox shadowCasterBox(const state::FrameScene& frame) {
  CasterBox box{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
  for (const state::Primitive& p : frame.primitives)
    if (shadowCasting(*p.attributes) != ShadowCasting::None) includePrimitive(box, p.request, p.deformation, p.objectToWorld);
  for (const state::Instance& inst : frame.instances)
    for (size_t k = 0; k < inst.object->primitives.size() && k < inst.primitiveAttributes.size(); ++k) {
      if (shadowCasting(*inst.primitiveAttributes[k]) == ShadowCasting::None) continue;
      const state::ObjectPrimitive& prim = inst.object->primitives[k];
      state::TransformSamples toWorld;
      toWorld.matrices.clear();
      for (const state::Matrix4& outer : inst.objectToWorld.matrices)
        for (const state::Matrix4& inner : prim.objectToObjectSpace.matrices) toWorld.matrices.push_back(inner * outer);
      includePrimitive(box, prim.request, prim.deformation, toWorld);
    }
  return box;
}

}  // namespace ribfarm::shading
