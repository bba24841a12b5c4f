#include "Integrator.h"

#include <cmath>
#include <limits>

namespace ribfarm::render {
namespace {

constexpr int kMaxLayers = 64;  // transparent surfaces a ray goes through before it stops

// Attribute colours hold ColorSamples values; the renderer works in RGB.
Vec3f rgb(const std::vector<float>& c) {
  if (c.size() >= 3) return {c[0], c[1], c[2]};
  float g = c.empty() ? 1.f : c[0];
  return {g, g, g};
}

RTCRayHit makeRayHit(Vec3f origin, Vec3f direction, float tnear, float tfar, float time) {
  RTCRayHit rh{};
  rh.ray.org_x = origin.x;
  rh.ray.org_y = origin.y;
  rh.ray.org_z = origin.z;
  rh.ray.dir_x = direction.x;
  rh.ray.dir_y = direction.y;
  rh.ray.dir_z = direction.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = time;
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// Whether something that casts shadows lies between P and the light.
bool inShadow(const RenderScene& scene, Vec3f P, const LightSample& s, float time, TraceCounters& counters) {
  Vec3f toLight = -s.L;
  float lengthToLight = length(toLight);
  if (!(lengthToLight > 0)) return false;
  Vec3f dir = toLight / lengthToLight;
  // Start off the surface by an amount relative to the scene's scale at P.
  float scale = std::fmax(std::fmax(std::fabs(P.x), std::fabs(P.y)), std::fmax(std::fabs(P.z), 1.f));
  float tnear = 1e-4f * scale;
  float tfar = std::isfinite(s.distance) ? s.distance * (1 - 1e-4f) : std::numeric_limits<float>::infinity();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  ++counters.shadowRays;
  if (scene.allCastShadows()) {
    RTCRay ray = makeRayHit(P, dir, tnear, tfar, time).ray;
    rtcOccluded1(scene.embree(), &context, &ray);
    return ray.tfar < 0;  // Embree marks an occluded ray with tfar = -inf
  }
  // Some objects do not cast shadows: walk the hits and skip them.
  for (int layer = 0; layer < kMaxLayers && tnear < tfar; ++layer) {
    RTCRayHit rh = makeRayHit(P, dir, tnear, tfar, time);
    rtcIntersect1(scene.embree(), &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    if (scene.object(scene.instance(rh.hit.instID[0]), rh.hit.geomID).castsShadows) return true;
    tnear = rh.ray.tfar + std::fmax(1e-5f * rh.ray.tfar, 1e-6f);
    ++counters.shadowRays;
  }
  return false;
}

}  // namespace

RaySample traceCameraRay(const RenderScene& scene, Ray ray, TraceCounters& counters) {
  RaySample out;
  out.depth = std::numeric_limits<float>::infinity();
  Vec3f opacity;  // accumulated, per channel
  Vec3f unitDir = normalize(ray.direction);
  thread_local std::vector<LightSample> lightSamples;  // reused: no allocation per ray
  for (int layer = 0; layer < kMaxLayers && ray.tnear < ray.tfar; ++layer) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh = makeRayHit(ray.origin, ray.direction, ray.tnear, ray.tfar, ray.time);
    rtcIntersect1(scene.embree(), &context, &rh);
    ++counters.cameraRays;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;

    const SceneInstance* instance = scene.instance(rh.hit.instID[0]);
    const SceneObject& object = scene.object(instance, rh.hit.geomID);
    HitRecord hit = hitRecord(rh, ray.origin, ray.direction);
    SceneInstance::Placement placement;
    if (instance) {  // the shape lives in its definition's space: hand it the ray there
      placement = instance->at(ray.time);
      hit.origin = transformPoint(placement.toObject, ray.origin);
      hit.direction = transformVector(placement.toObject, ray.direction);
    }
    SurfaceHit s;
    object.shape->surface(hit, s, false);
    if (instance) {
      s.P = transformPoint(placement.toWorld, s.P);
      s.Ng = normalize(transformNormal(placement.toObject, s.Ng));
      s.N = normalize(transformNormal(placement.toObject, s.N));
      s.dPdu = transformVector(placement.toWorld, s.dPdu);
      s.dPdv = transformVector(placement.toWorld, s.dPdv);
    }
    if (object.flipNormals) {
      s.Ng = -s.Ng;
      s.N = -s.N;
    }
    // Continue past this surface from just beyond the hit, relative to the distance.
    float t = rh.ray.tfar;
    ray.tnear = t + std::fmax(1e-5f * t, 1e-6f);
    if (object.oneSided && dot(s.Ng, unitDir) > 0) continue;
    if (!std::isfinite(out.depth)) out.depth = t * ray.depthPerT;
    if (object.matte) break;  // a holdout: hides what is behind it and adds nothing

    ShadingGlobals g;
    g.P = s.P;
    g.N = s.N;
    g.Ng = s.Ng;
    g.I = unitDir;
    const state::Attributes& a = *object.attributes;
    g.Cs = s.hasCs ? s.Cs : rgb(a.color);
    g.Os = s.hasOs ? s.Os : rgb(a.opacity);
    g.u = s.u;
    g.v = s.v;
    g.s = s.s;
    g.t = s.t;
    // Each light once per shading point; shadows only for lights that ask for them.
    lightSamples.clear();
    for (const SceneLight* light : object.lights) {
      LightSample ls = light->shader->illuminate(s.P);
      if (light->shadows && !ls.ambient && inShadow(scene, s.P, ls, ray.time, counters)) ls.Cl = {};
      lightSamples.push_back(ls);
    }
    g.lights = lightSamples;
    Vec3f Ci, Oi;
    object.surface->shade(g, Ci, Oi);
    ++counters.shadingPoints;
    Vec3f remaining = Vec3f{1, 1, 1} - opacity;
    out.color += remaining * Ci;
    opacity += remaining * Oi;
    if (!object.mayBeTransparent || (opacity.x >= 1 && opacity.y >= 1 && opacity.z >= 1)) break;
  }
  out.alpha = (opacity.x + opacity.y + opacity.z) / 3;
  return out;
}

}  // namespace ribfarm::render
