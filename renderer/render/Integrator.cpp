#include "renderer/render/Integrator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include "renderer/geometry/VectorTransforms.h"
#include "renderer/shading/ShadingContext.h"

namespace ribfarm::render {

using geometry::SurfaceHit;
using geometry::SurfaceNeeds;
using geometry::hitRecord;
using geometry::kNeedsColors;
using geometry::kNeedsNg;
using geometry::kNeedsNormal;
using geometry::kNeedsParameters;
using geometry::kNeedsPosition;
using geometry::transformNormal;
using geometry::transformPoint;
using geometry::transformVector;

namespace {

using shading::ShadingContext;
using shading::ShadingGlobals;

constexpr int kMaxLayers = 64;  // transparent surfaces a ray goes through before it stops
// Layers shaded in batches: the first hit, and what a transparent first hit lets through (a
// cloud's back face behind its front one, a sky dome behind a window).
constexpr size_t kBatchedLayers = 2;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

RTCRayHit makeRayHit(Vec3f origin, Vec3f direction, float tnear, float tfar, float time, unsigned mask) {
  RTCRayHit rh;  // every field Embree reads is set (no clearing of the whole record per ray)
  rh.ray.org_x = origin.x;
  rh.ray.org_y = origin.y;
  rh.ray.org_z = origin.z;
  rh.ray.dir_x = direction.x;
  rh.ray.dir_y = direction.y;
  rh.ray.dir_z = direction.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = time;
  rh.ray.mask = mask;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// A start offset for rays leaving P, relative to the scene's scale there.
float offsetAt(Vec3f P) {
  return 1e-4f * std::fmax(std::fmax(std::fabs(P.x), std::fabs(P.y)), std::fmax(std::fabs(P.z), 1.f));
}

struct Hit {
  const SceneObject* object = nullptr;
  SurfaceHit surface;
  float t = 0;
};

// What one ray in flight works on. Fields the shaders do not read keep stale values.
struct Scratch {
  Hit hit;
  ShadingGlobals globals;
  bool reused = false;  // a batched layer whose Ci and Oi came from shading cells
};

// A camera ray's layer as a blend of shading cells: slots in the tracer's cells.
struct CellBlend {
  std::array<uint32_t, 4> slot{};
  std::array<float, 4> weight{};
  int count = 0;
};

}  // namespace

class CameraRayTracer::SceneTracer final : public shading::RayTracer {
 public:
  SceneTracer(const RenderScene& scene, TraceCounters& counters, const ShadingReuse& reuse)
      : scene_(scene), counters_(counters), reuse_(reuse) {}

  // The surfaces along `ray`, shaded and composited front to back, into `seen`. `first`, when
  // given, is the ray's first intersection, already found (rtcIntersect1 of makeRayHit(ray)).
  // An out-parameter, not a return value: the caller's copy of a returned RaySample read it
  // back wider than it was written, a store-forwarding stall on every camera ray.
  // `shaded[k]`, where not null, is layer k already shaded (shadeFirstLayers()).
  using ShadedLayers = std::array<const Scratch*, kBatchedLayers>;
  // `camera`, for a camera ray, lets its layers beyond the batched ones take shading from cells.
  void along(ShadingContext& ctx, const Ray& ray, const RTCRayHit* first, RaySample& seen, ShadedLayers shaded = {},
             const CameraRay* camera = nullptr);
  // Shades, in batches by shaders, the first kBatchedLayers layers of the rays where each is
  // a surface that batches (shadedInBatches, not a one-sided back): the first hits, then the
  // next hits of those that let light through. The same pixels as along() shading each.
  void shadeFirstLayers(std::span<const CameraRay> rays, std::span<const RTCRayHit> hits, std::span<ShadingContext> contexts);
  // A context for each ray (its random numbers, its lights), kept from its batched first layer
  // through the rest of its path; the storage is reused from call to call.
  std::span<ShadingContext> cameraContexts(std::span<const CameraRay> rays) {
    cameraContexts_.clear();
    cameraContexts_.reserve(rays.size());  // none moves once made: along() holds references
    for (const CameraRay& r : rays) {
      cameraContexts_.emplace_back(scene(), *this, r.key, r.ray.time);
      cameraContexts_.back().recordInto(r.records);
    }
    return cameraContexts_;
  }
  // Ray i's layers as shadeFirstLayers() shaded them.
  ShadedLayers shadedLayers(size_t i) const {
    ShadedLayers layers{};
    for (size_t k = 0; k < kBatchedLayers && batchShaded_[k][i]; ++k) layers[k] = &batchScratch_[k][i];
    return layers;
  }
  const shading::FrameShading& scene() const { return scene_.shading(); }
  const RenderScene& renderScene() const { return scene_; }
  // What along() makes of a camera ray whose first intersection `first` found nothing, into
  // `seen`, without the call: black, transparent, infinitely far. False for any other ray.
  bool missed(const Ray& ray, const RTCRayHit& first, RaySample& seen) {
    if (!(ray.tnear < ray.tfar) || first.hit.geomID != RTC_INVALID_GEOMETRY_ID) return false;
    ++counters_.cameraRays;
    seen = RaySample{};
    seen.depth = kInfinity;
    return true;
  }
  // Embree's nearest hit for the ray in rh (rh.hit.geomID stays invalid for a miss).
  void nearestHit(RTCRayHit& rh) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect1(scene_.embree(), &context, &rh);
  }

  Vec3f trace(ShadingContext& ctx, Vec3f P, Vec3f R) override;
  Vec3f transmission(ShadingContext& ctx, Vec3f P, Vec3f dir, float distance) override;
  float hitDistance(ShadingContext& ctx, Vec3f P, Vec3f dir, float distance) override;

 private:
  // The scratch of one nesting level (a shader's trace() or shadow ray inside another ray's
  // shading); each level is allocated once and stays put, so outer levels' references stay
  // valid as nesting deepens (a vector of pointers: a deque's indexing cost more per ray).
  class Level {
   public:
    explicit Level(SceneTracer& t) : tracer_(t) {
      if (t.depth_ == t.scratch_.size()) t.deepen();
      scratch_ = t.scratch_[t.depth_++].get();
    }
    ~Level() { --tracer_.depth_; }
    Level(const Level&) = delete;
    Level& operator=(const Level&) = delete;
    Scratch& operator*() const { return *scratch_; }

   private:
    SceneTracer& tracer_;
    Scratch* scratch_;
  };

  // The first surface along the ray at or beyond rh's tnear, completed in world space with
  // what its shaders read and `extra`; false for a miss.
  // The ray is rh's own (origin, direction, time); vectors go by reference, as handing them
  // over in registers packed them through memory in a way that stalled every camera ray.
  bool intersect(RTCRayHit& rh, SurfaceNeeds extra, Hit& hit);
  // The hit Embree reported in rh (not a miss), completed as intersect() does.
  void complete(const RTCRayHit& rh, SurfaceNeeds extra, Hit& hit) const;
  void globals(const Hit& hit, const Vec3f& eye, float time, ShadingGlobals& g) const;

  // A scratch for a level deeper than any so far; apart, so that Level's constructor inlines.
  [[gnu::noinline]] void deepen() { scratch_.push_back(std::make_unique<Scratch>()); }

  const RenderScene& scene_;
  TraceCounters& counters_;
  std::vector<std::unique_ptr<Scratch>> scratch_;
  size_t depth_ = 0;
  // The rays' `batchable` points, in groups by their shaders.
  // Points are batched by their shaders, and by whether their surface was displaced already
  // (SceneObject::displaced: its displacement shader does not run again).
  struct BatchShaders {
    const shading::AttributeShaders* shaders;
    bool displaced;
    bool operator==(const BatchShaders&) const = default;
    bool operator<(const BatchShaders& o) const { return shaders != o.shaders ? shaders < o.shaders : displaced < o.displaced; }
  };
  using Batchable = std::vector<std::pair<BatchShaders, size_t>>;
  void shadeGroups(Batchable& batchable, std::vector<Scratch>& scratch, std::span<ShadingContext> contexts,
                   std::vector<uint8_t>& shaded);

  // Whether a camera ray's hit rh on `object` may take its shading from cells.
  // Not a CSG solid's (its hits' normals turn where the solid does).
  bool reusesShading(const SceneObject& object, const RTCRayHit& rh, const CameraRay& ray) const {
    if (!reuse_.on || ray.records || !(object.shadingRate * float(reuse_.samplesPerPixel) > 1)) return false;
    const SceneInstance* instance = scene_.instance(rh.hit.instID[0]);
    return !instance || !instance->solid;
  }
  // Embree's geometric normal of hit rh in world space (an instance's is in its own).
  Vec3f worldNormal(const RTCRayHit& rh) const {
    const Vec3f Ng{rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
    const SceneInstance* instance = scene_.instance(rh.hit.instID[0]);
    return instance ? transformNormal(instance->at(rh.ray.time).toObject, Ng) : Ng;
  }
  // The cells whose blend shades the hit rh of `ray` on `object` (their rays' hits queued for
  // shading where new), or false where no cell's rays hit the same surface as rh.
  // `layer`: the hit's number along the ray (0 the first; transparent surfaces let more through).
  bool blendOfCells(const RTCRayHit& rh, const CameraRay& ray, const SceneObject& object, uint8_t layer, CellBlend& blend);
  // The slot of cell `key`, its ray traced and queued for shading when new.
  uint32_t cellSlot(const CellKey& key);
  // Shades the queued cells, in batches by shaders, into their slots.
  void shadeQueuedCells();
  // Ci and Oi of the rays' batched `layer` that took them from cells (the cells shaded first).
  void fillFromCells(size_t layer);
  // The blend of the cells' shading (all shaded).
  void blended(const CellBlend& blend, Vec3f& Ci, Vec3f& Oi) const;

  ShadingReuse reuse_;
  struct CellShading {
    bool traced = false;  // its ray hit something, at t
    float t = 0;
    CellHit hit;
    bool usable = false;  // ... a surface whose shading samples may share
    Vec3f Ci, Oi;
  };
  std::unordered_map<CellKey, uint32_t, CellKeyHash> cellSlots_;  // every cell this tracer shaded
  std::vector<CellShading> cells_;                                 // by slot
  std::array<std::vector<CellBlend>, kBatchedLayers> blends_;      // by batched layer and camera ray
  std::vector<Scratch> queuedCells_;                               // the cells to shade next
  struct QueuedCell {
    CellKey key;
    uint32_t slot;
    Vec3f incident;  // the cell's ray's direction
  };
  std::vector<QueuedCell> queued_;
  std::vector<ShadingContext> cellContexts_;
  std::vector<uint8_t> cellsShaded_;

  std::array<std::vector<Scratch>, kBatchedLayers> batchScratch_;  // the layers shaded in batches, by ray
  // Flags by ray (bytes: a vector<bool>'s bit arithmetic cost more on every ray).
  std::array<std::vector<uint8_t>, kBatchedLayers> batchShaded_;
  std::array<std::vector<uint32_t>, kBatchedLayers> reusedRays_;  // the rays whose layer takes cells' shading
  std::vector<Vec3f> batchOpacity_;
  std::vector<ShadingContext> cameraContexts_;
  // shadeFirstLayers()'s and shadeGroups()'s lists, kept between calls.
  Batchable batchable_;
  std::vector<ShadingGlobals*> batchPoints_;
  std::vector<ShadingContext*> batchContexts_;
};

bool CameraRayTracer::SceneTracer::intersect(RTCRayHit& rh, SurfaceNeeds extra, Hit& out) {
  nearestHit(rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  complete(rh, extra, out);
  return true;
}

void CameraRayTracer::SceneTracer::complete(const RTCRayHit& solidOrSurfaceHit, SurfaceNeeds extra, Hit& out) const {
  const SceneInstance* instance = scene_.instance(solidOrSurfaceHit.hit.instID[0]);
  // A CSG solid's hit is its leaf surface's, marked where the solid turns the normal round.
  const bool inverted = instance && instance->solid && (solidOrSurfaceHit.hit.primID & SolidGeometry::kInvertedHit);
  RTCRayHit unmarked;
  if (inverted) {
    unmarked = solidOrSurfaceHit;
    unmarked.hit.primID &= ~SolidGeometry::kInvertedHit;
  }
  const RTCRayHit& rh = inverted ? unmarked : solidOrSurfaceHit;
  const SceneObject& object = scene_.object(instance, rh.hit.geomID);
  const SurfaceNeeds wanted = object.needs | extra | (object.oneSided ? kNeedsNg : 0);
  const SurfaceNeeds needs = wanted & ~object.sameEverywhere;
  SurfaceHit& s = out.surface;
  if (wanted & object.sameEverywhere & kNeedsColors) s.hasCs = s.hasOs = false;  // the object's colour and opacity
  if (!needs) {
    s.variables.clear();  // a constant-coloured surface under a shader that reads nothing else
  } else if (!instance) {
    object.shape->surface(hitRecord(rh), s, needs);
  } else {  // the shape lives in its definition's space: hand it the ray there
    const Vec3f origin{rh.ray.org_x, rh.ray.org_y, rh.ray.org_z}, direction{rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z};
    const SceneInstance::Placement placement = instance->at(rh.ray.time);
    object.shape->surface(hitRecord(rh, transformPoint(placement.toObject, origin), transformVector(placement.toObject, direction)),
                          s, needs);
    if (needs & kNeedsPosition) s.P = transformPoint(placement.toWorld, s.P);
    if (needs & kNeedsNg) s.Ng = normalize(transformNormal(placement.toObject, s.Ng));
    if (needs & kNeedsNormal) s.N = normalize(transformNormal(placement.toObject, s.N));
    if (needs & kNeedsParameters) {
      s.dPdu = transformVector(placement.toWorld, s.dPdu);
      s.dPdv = transformVector(placement.toWorld, s.dPdv);
    }
  }
  if (object.flipNormals != inverted) {
    s.Ng = -s.Ng;
    s.N = -s.N;
  }
  out.object = &object;
  out.t = rh.ray.tfar;
}

void CameraRayTracer::SceneTracer::globals(const Hit& hit, const Vec3f& eye, float time, ShadingGlobals& g) const {
  const SurfaceHit& s = hit.surface;
  const SurfaceNeeds needs = hit.object->needs;
  // What the shaders read is set (the rest keeps stale values); Ps, L, Cl, Ol are the lights'.
  g.Ci = g.Oi = {};
  g.time = time;
  g.variables = s.variables;
  if (needs & kNeedsPosition) {
    g.P = s.P;
    g.E = eye;
    g.I = s.P - eye;
  }
  if (needs & kNeedsNg) g.Ng = s.Ng;
  if (needs & kNeedsNormal) g.N = s.N;
  if (needs & kNeedsColors) {
    g.Cs = s.hasCs ? s.Cs : hit.object->color;
    g.Os = s.hasOs ? s.Os : hit.object->opacity;
  }
  if (needs & kNeedsParameters) {
    g.s = s.s;
    g.t = s.t;
    g.u = s.u;
    g.v = s.v;
    g.dPdu = s.dPdu;
    g.dPdv = s.dPdv;
    // One pixel's footprint at P, in u and v: a disk of the pixel's size across the ray,
    // projected along the ray onto the surface's tangent plane (longer where the ray grazes
    // it). A point (du, dv) of the plane lies in it where the part of du dPdu + dv dPdv across
    // the ray is at most the disk's radius r: an ellipse d^T Q d <= r^2, whose extents in u
    // and v are r sqrt((Q^-1)_uu) and r sqrt((Q^-1)_vv).
    const shading::FrameShading& f = scene_.shading();
    const float footprint = f.pixelSize() * (f.perspective() ? length(s.P - eye) : 1.f);
    const Vec3f ray = s.P - eye;
    const float rayLength = length(ray);
    const Vec3f d = rayLength > 0 ? ray / rayLength : Vec3f{};
    const Vec3f across_u = s.dPdu - d * dot(s.dPdu, d), across_v = s.dPdv - d * dot(s.dPdv, d);
    const float a = dot(across_u, across_u), b = dot(across_u, across_v), c = dot(across_v, across_v);
    const float det = a * c - b * b;
    // Where dPdu and dPdv (as seen across the ray) are nearly parallel, or one is zero (a
    // sphere's pole), each direction alone: r over its length across the ray.
    const bool ellipse = a > 0 && c > 0 && det > 1e-6f * a * c;
    auto extent = [&](float tangent, float other, float own) {
      if (tangent <= 0) return 0.f;  // no such direction
      const float e = ellipse ? footprint * std::sqrt(other / det) : own > 0 ? footprint / std::sqrt(own) : 1.f;
      return std::isfinite(e) ? std::fmin(e, 1.f) : 1.f;
    };
    g.du = extent(length(s.dPdu), c, a);
    g.dv = extent(length(s.dPdv), a, c);
  }
}

void CameraRayTracer::SceneTracer::shadeFirstLayers(std::span<const CameraRay> rays, std::span<const RTCRayHit> hits,
                                                    std::span<ShadingContext> contexts) {
  for (size_t k = 0; k < kBatchedLayers; ++k) {
    batchShaded_[k].assign(rays.size(), 0);
    reusedRays_[k].clear();
    if (batchScratch_[k].size() < rays.size()) batchScratch_[k].resize(rays.size());
    if (blends_[k].size() < rays.size()) blends_[k].resize(rays.size());
  }
  // Rays by the shaders of their first hit, in ray order within each.
  Batchable& batchable = batchable_;
  batchable.clear();
  for (size_t i = 0; i < rays.size(); ++i) {
    const RTCRayHit& rh = hits[i];
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || !(rays[i].ray.tnear < rays[i].ray.tfar)) continue;
    const SceneObject& object = scene_.object(scene_.instance(rh.hit.instID[0]), rh.hit.geomID);
    if (!object.shadedInBatches) continue;
    Scratch& sc = batchScratch_[0][i];
    sc.reused = reusesShading(object, rh, rays[i]) && blendOfCells(rh, rays[i], object, 0, blends_[0][i]);
    if (sc.reused) {  // what along() and the next layer read of it: its distance, and Ci and Oi below
      sc.hit.object = &object;
      sc.hit.t = rh.ray.tfar;
      batchShaded_[0][i] = 1;
      reusedRays_[0].push_back(uint32_t(i));
      continue;
    }
    complete(rh, 0, sc.hit);
    if (object.oneSided && dot(sc.hit.surface.Ng, rays[i].ray.direction) > 0) continue;  // along() passes it by
    globals(sc.hit, rays[i].ray.origin, rays[i].ray.time, sc.globals);
    contexts[i].setObject(object.shading.get(), sc.globals.Ng);
    contexts[i].setIncident(rays[i].ray.direction);
    batchable.push_back({{object.shading->shaders, object.displaced}, i});
  }
  shadeGroups(batchable, batchScratch_[0], contexts, batchShaded_[0]);
  fillFromCells(0);
  // The next layer of the rays whose shaded layers let light through, found as along() finds
  // it, and their opacity so far composited as along() composites it.
  std::vector<Vec3f>& opacity = batchOpacity_;
  opacity.assign(rays.size(), Vec3f{});
  for (size_t k = 1; k < kBatchedLayers; ++k) {
    batchable.clear();
    for (size_t i = 0; i < rays.size(); ++i) {
      if (!batchShaded_[k - 1][i]) continue;
      const Scratch& before = batchScratch_[k - 1][i];
      const Ray& ray = rays[i].ray;
      opacity[i] += (Vec3f{1, 1, 1} - opacity[i]) * before.globals.Oi;
      const float tnear = before.hit.t + std::fmax(1e-5f * before.hit.t, 1e-6f);
      if ((opacity[i].x >= 1 && opacity[i].y >= 1 && opacity[i].z >= 1) || !(tnear < ray.tfar)) continue;
      Scratch& sc = batchScratch_[k][i];
      RTCRayHit rh = makeRayHit(ray.origin, ray.direction, tnear, ray.tfar, ray.time, shading::kSeenByRays);
      nearestHit(rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      const SceneObject& object = scene_.object(scene_.instance(rh.hit.instID[0]), rh.hit.geomID);
      if (!object.shadedInBatches) continue;
      sc.reused = reusesShading(object, rh, rays[i]) && blendOfCells(rh, rays[i], object, uint8_t(k), blends_[k][i]);
      if (sc.reused) {
        sc.hit.object = &object;
        sc.hit.t = rh.ray.tfar;
        batchShaded_[k][i] = 1;
        reusedRays_[k].push_back(uint32_t(i));
        continue;
      }
      complete(rh, 0, sc.hit);
      if (object.oneSided && dot(sc.hit.surface.Ng, ray.direction) > 0) continue;
      globals(sc.hit, ray.origin, ray.time, sc.globals);
      contexts[i].setObject(object.shading.get(), sc.globals.Ng);
      contexts[i].setIncident(ray.direction);
      batchable.push_back({{object.shading->shaders, object.displaced}, i});
    }
    shadeGroups(batchable, batchScratch_[k], contexts, batchShaded_[k]);
    fillFromCells(k);
  }
}

void CameraRayTracer::SceneTracer::fillFromCells(size_t layer) {
  if (!queued_.empty()) shadeQueuedCells();
  for (const uint32_t i : reusedRays_[layer]) {
    ShadingGlobals& g = batchScratch_[layer][i].globals;
    blended(blends_[layer][i], g.Ci, g.Oi);
  }
}

void CameraRayTracer::SceneTracer::blended(const CellBlend& blend, Vec3f& Ci, Vec3f& Oi) const {
  Ci = Oi = {};
  for (int c = 0; c < blend.count; ++c) {
    const CellShading& cell = cells_[blend.slot[size_t(c)]];
    Ci += cell.Ci * blend.weight[size_t(c)];
    Oi += cell.Oi * blend.weight[size_t(c)];
  }
}

void CameraRayTracer::SceneTracer::shadeGroups(Batchable& batchable, std::vector<Scratch>& scratch,
                                               std::span<ShadingContext> contexts, std::vector<uint8_t>& shaded) {
  const auto byShaders = [](const auto& a, const auto& b) { return a.first < b.first; };
  if (!std::is_sorted(batchable.begin(), batchable.end(), byShaders))  // one shader, often: nothing to sort
    std::stable_sort(batchable.begin(), batchable.end(), byShaders);
  std::vector<ShadingGlobals*>& points = batchPoints_;
  std::vector<ShadingContext*>& ctxs = batchContexts_;
  for (size_t k = 0; k < batchable.size();) {
    size_t end = k;
    points.clear();
    ctxs.clear();
    for (; end < batchable.size() && batchable[end].first == batchable[k].first; ++end) {
      points.push_back(&scratch[batchable[end].second].globals);
      ctxs.push_back(&contexts[batchable[end].second]);
      shaded[batchable[end].second] = 1;
    }
    const shading::AttributeShaders& shaders = *batchable[k].first.shaders;
    if (shaders.displacement && !batchable[k].first.displaced) shaders.displacement->displaceBatch(points, ctxs);
    shaders.surface->shadeBatch(points, ctxs);
    if (shaders.atmosphere) shaders.atmosphere->shadeBatch(points, ctxs);
    k = end;
  }
}

bool CameraRayTracer::SceneTracer::blendOfCells(const RTCRayHit& rh, const CameraRay& ray, const SceneObject& object,
                                               uint8_t layer, CellBlend& blend) {
  // Where a cell's rays are not on the sample's surface (at a silhouette, a crease), the
  // quarter cells, down to those holding one sample.
  for (float rate = object.shadingRate; rate * float(reuse_.samplesPerPixel) > 1; rate /= 4) {
    const CellPosition at = cellPosition(ray.rx, ray.ry, rate);
    blend.count = object.smoothShading ? 4 : 1;
    bool same = true;
    for (uint32_t c = 0; c < uint32_t(blend.count) && same; ++c) {
      const uint32_t slot = cellSlot({at.x + int32_t(c & 1), at.y + int32_t(c >> 1), rate, object.smoothShading, layer});
      same = cells_[slot].usable && sameSurface(cells_[slot].hit, rh, worldNormal(rh));
      blend.slot[c] = slot;
      blend.weight[c] = !object.smoothShading ? 1.f : ((c & 1) ? at.fu : 1 - at.fu) * ((c >> 1) ? at.fv : 1 - at.fv);
    }
    if (same) return true;
  }
  return false;
}

uint32_t CameraRayTracer::SceneTracer::cellSlot(const CellKey& key) {
  const auto [found, added] = cellSlots_.try_emplace(key, uint32_t(cells_.size()));
  const uint32_t slot = found->second;
  if (!added) return slot;
  cells_.emplace_back();
  // The camera ray through the cell's point, as CameraSampler makes one without lens or time;
  // from beyond its hit of the layer before, as along() goes on.
  const RasterPoint at = cellRaster(key);
  const Ray ray = reuse_.camera->generate(at.x, at.y, 0, 0, 0);
  float tnear = ray.tnear;
  if (key.layer > 0) {
    CellKey before = key;
    --before.layer;
    const CellShading& previous = cells_[cellSlot(before)];
    if (!previous.traced) return slot;
    tnear = previous.t + std::fmax(1e-5f * previous.t, 1e-6f);
  }
  if (!(tnear < ray.tfar)) return slot;
  RTCRayHit rh = makeRayHit(ray.origin, ray.direction, tnear, ray.tfar, ray.time, shading::kSeenByRays);
  nearestHit(rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return slot;
  CellShading& cell = cells_[slot];
  cell.traced = true;
  cell.t = rh.ray.tfar;
  // Shared only where a sample's own would be shaded in a batch, not on a solid, not grazing.
  const SceneInstance* instance = scene_.instance(rh.hit.instID[0]);
  if (instance && instance->solid) return slot;
  const SceneObject& object = scene_.object(instance, rh.hit.geomID);
  if (!object.shadedInBatches || !cellHit(rh, worldNormal(rh), reuse_, key.rate, cell.hit)) return slot;
  if (queuedCells_.size() <= queued_.size()) queuedCells_.resize(queued_.size() + 1);
  Scratch& sc = queuedCells_[queued_.size()];
  complete(rh, 0, sc.hit);
  if (object.oneSided && dot(sc.hit.surface.Ng, ray.direction) > 0) return slot;  // not seen: nothing to share
  cell.usable = true;
  globals(sc.hit, ray.origin, ray.time, sc.globals);
  queued_.push_back({key, slot, ray.direction});
  return slot;
}

void CameraRayTracer::SceneTracer::shadeQueuedCells() {
  cellContexts_.clear();
  cellContexts_.reserve(queued_.size());  // none moves once made: the batches hold pointers
  Batchable& batchable = batchable_;
  batchable.clear();
  for (size_t k = 0; k < queued_.size(); ++k) {
    const Scratch& sc = queuedCells_[k];
    const SceneObject& object = *sc.hit.object;
    ShadingContext& ctx = cellContexts_.emplace_back(scene(), *this, cellSampleKey(reuse_.frame, queued_[k].key), 0.f);
    ctx.setObject(object.shading.get(), sc.globals.Ng);
    ctx.setIncident(queued_[k].incident);
    batchable.push_back({{object.shading->shaders, object.displaced}, k});
  }
  cellsShaded_.assign(queued_.size(), 0);
  shadeGroups(batchable, queuedCells_, cellContexts_, cellsShaded_);
  for (size_t k = 0; k < queued_.size(); ++k) {
    cells_[queued_[k].slot].Ci = queuedCells_[k].globals.Ci;
    cells_[queued_[k].slot].Oi = queuedCells_[k].globals.Oi;
  }
  counters_.shadingPoints += queued_.size();
  queued_.clear();
}

void CameraRayTracer::SceneTracer::along(ShadingContext& ctx, const Ray& ray, const RTCRayHit* first, RaySample& seen,
                                         ShadedLayers shaded, const CameraRay* camera) {
  RaySample out;
  out.depth = kInfinity;
  Vec3f opacity;  // accumulated, per channel
  float tnear = ray.tnear;
  for (int layer = 0; layer < kMaxLayers && tnear < ray.tfar; ++layer) {
    if (size_t(layer) < kBatchedLayers && shaded[size_t(layer)]) {  // found, intersected and shaded in a batch
      const Scratch& done = *shaded[size_t(layer)];
      const float t = done.hit.t;
      ++counters_.cameraRays;
      if (!done.reused) ++counters_.shadingPoints;  // cells count as they are shaded
      tnear = t + std::fmax(1e-5f * t, 1e-6f);
      if (!std::isfinite(out.depth)) out.depth = t * ray.depthPerT;
      Vec3f remaining = Vec3f{1, 1, 1} - opacity;
      out.color += remaining * done.globals.Ci;
      opacity += remaining * done.globals.Oi;
      if (opacity.x >= 1 && opacity.y >= 1 && opacity.z >= 1) break;
      continue;
    }
    // The scratch of this nesting level, taken only by layers not shaded in a batch (the
    // same one for each: a layer's hit and globals are done with when the next begins).
    Level level(*this);
    Hit& hit = (*level).hit;
    ShadingGlobals& g = (*level).globals;
    bool found;
    RTCRayHit next;
    const RTCRayHit& rh = layer == 0 && first ? *first : next;
    if (layer == 0 && first) {
      found = first->hit.geomID != RTC_INVALID_GEOMETRY_ID;
      if (found) complete(*first, 0, hit);
    } else {
      next = makeRayHit(ray.origin, ray.direction, tnear, ray.tfar, ray.time, shading::kSeenByRays);
      found = intersect(next, 0, hit);
    }
    ++(ctx.rayLevel() == 0 ? counters_.cameraRays : counters_.tracedRays);
    if (!found) break;
    const SceneObject& object = *hit.object;
    // Continue past this surface from just beyond the hit, relative to the distance.
    tnear = hit.t + std::fmax(1e-5f * hit.t, 1e-6f);
    if (object.oneSided && dot(hit.surface.Ng, ray.direction) > 0) continue;  // facing away
    if (!std::isfinite(out.depth)) out.depth = hit.t * ray.depthPerT;
    if (object.matte) break;  // a holdout: hides what is behind it and adds nothing
    CellBlend blend;
    if (camera && object.shadedInBatches && reusesShading(object, rh, *camera) &&
        blendOfCells(rh, *camera, object, uint8_t(layer), blend)) {
      if (!queued_.empty()) shadeQueuedCells();
      blended(blend, g.Ci, g.Oi);
    } else {
      const shading::AttributeShaders& shaders = *object.shading->shaders;
      globals(hit, ray.origin, ray.time, g);
      ctx.setObject(object.shading.get(), g.Ng);
      ctx.setIncident(ray.direction);
      if (shaders.displacement && !object.displaced) shaders.displacement->displace(g, ctx);
      shaders.surface->shade(g, ctx);
      if (shaders.atmosphere) shaders.atmosphere->shade(g, ctx);
      ++counters_.shadingPoints;
    }
    Vec3f remaining = Vec3f{1, 1, 1} - opacity;
    out.color += remaining * g.Ci;
    opacity += remaining * g.Oi;
    if (opacity.x >= 1 && opacity.y >= 1 && opacity.z >= 1) break;
  }
  // The clamp gives an opaque ray 1: saying so up front spares most rays waiting on the division.
  const float opacities = opacity.x + opacity.y + opacity.z;
  out.alpha = opacities >= 3 ? 1.f : std::clamp(opacities / 3, 0.f, 1.f);
  seen = out;
}

Vec3f CameraRayTracer::SceneTracer::trace(ShadingContext& ctx, Vec3f P, Vec3f R) {
  const shading::ObjectShading* from = ctx.object();
  Vec3f fromNg = ctx.surfaceNormal();
  Ray ray;
  ray.origin = P;
  ray.direction = R;
  ray.tnear = offsetAt(P);
  ray.tfar = kInfinity;
  ray.time = ctx.time();
  RaySample seen;
  along(ctx, ray, nullptr, seen);
  if (!from) return seen.color;
  // Interior or Exterior of the surface that traced: refraction goes in, reflection stays out.
  const shading::VolumeShader* volume =
      dot(R, fromNg) < 0 ? from->shaders->interior.get() : from->shaders->exterior.get();
  if (!volume || !std::isfinite(seen.depth)) return seen.color;
  ShadingGlobals g;
  g.E = P;
  g.P = P + R * seen.depth;  // depthPerT is 1 for a unit direction: depth is the distance
  g.I = g.P - P;
  g.Ci = seen.color;
  g.Oi = Vec3f{seen.alpha, seen.alpha, seen.alpha};
  g.time = ctx.time();
  ctx.setObject(from, fromNg);
  volume->shade(g, ctx);
  return g.Ci;
}

Vec3f CameraRayTracer::SceneTracer::transmission(ShadingContext& ctx, Vec3f P, Vec3f dir, float distance) {
  const shading::FrameShading& frame = scene_.shading();
  float tfar = std::isfinite(distance) ? distance * (1 - 1e-4f) : kInfinity;
  // A ray that passes by every shadow caster (a sky sample above them all, lit from above the
  // horizon) cannot be blocked.
  if (frame.casters().missedBy(P, dir, tfar)) return {1, 1, 1};
  // Start off the surface on the side facing the light: along the ray alone, a point computed
  // on a large triangle can sit below its own surface by more than the offset.
  float tnear = offsetAt(P);
  Vec3f Ng = ctx.surfaceNormal();
  P = P + (dot(Ng, dir) < 0 ? -Ng : Ng) * tnear;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  ++counters_.shadowRays;
  if (!frame.partialCasters()) {
    RTCRay ray = makeRayHit(P, dir, tnear, tfar, ctx.time(), shading::kOpaqueCaster).ray;
    rtcOccluded1(scene_.embree(), &context, &ray);
    return ray.tfar < 0 ? Vec3f{} : Vec3f{1, 1, 1};  // Embree marks an occluded ray with tfar = -inf
  }
  // Some casters let light through in part: walk their hits front to back.
  Vec3f through{1, 1, 1};
  Level level(*this);
  Hit& hit = (*level).hit;
  for (int layer = 0; layer < kMaxLayers && tnear < tfar; ++layer) {
    RTCRayHit rh = makeRayHit(P, dir, tnear, tfar, ctx.time(), shading::kOpaqueCaster | shading::kPartialCaster);
    if (!intersect(rh, kNeedsColors, hit)) break;
    tnear = hit.t + std::fmax(1e-5f * hit.t, 1e-6f);
    const shading::ObjectShading& casts = *hit.object->shading;
    Vec3f blocked;
    switch (casts.casts) {
      case shading::ShadowCasting::None: continue;  // inside an instance of mixed casters
      case shading::ShadowCasting::Opaque: return {};
      case shading::ShadowCasting::Os: {
        if (casts.opaque) return {};
        blocked = hit.surface.hasOs ? hit.surface.Os : hit.object->opacity;
        break;
      }
      case shading::ShadowCasting::Shade: {
        ShadingGlobals& g = (*level).globals;
        globals(hit, P, ctx.time(), g);
        ctx.setObject(&casts, g.Ng);
        ctx.setForShadow(true);
        casts.shaders->surface->shade(g, ctx);
        ctx.setForShadow(false);
        ++counters_.shadingPoints;
        blocked = g.Oi;
        break;
      }
    }
    through = through * (Vec3f{1, 1, 1} - blocked);
    if (!(through.x > 0 || through.y > 0 || through.z > 0)) return {};
    ++counters_.shadowRays;
  }
  return through;
}

float CameraRayTracer::SceneTracer::hitDistance(ShadingContext& ctx, Vec3f P, Vec3f dir, float distance) {
  RTCRayHit rh = makeRayHit(P, dir, offsetAt(P), std::isfinite(distance) ? distance : kInfinity, ctx.time(), shading::kSeenByRays);
  nearestHit(rh);
  ++counters_.tracedRays;
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kInfinity : rh.ray.tfar;
}

CameraRayTracer::CameraRayTracer(const RenderScene& scene, TraceCounters& counters, const ShadingReuse& reuse)
    : tracer_(std::make_unique<SceneTracer>(scene, counters, reuse)) {}

CameraRayTracer::~CameraRayTracer() = default;

void CameraRayTracer::trace(std::span<const CameraRay> rays, std::span<RaySample> out) {
  firstHits_.resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i].ray;
    firstHits_[i] = makeRayHit(r.origin, r.direction, r.tnear, r.tfar, r.time, shading::kSeenByRays);
    if (r.tnear < r.tfar) tracer_->nearestHit(firstHits_[i]);  // else along() traces nothing for it either
  }
  if (!tracer_->renderScene().anyShadedInBatches()) {  // a scene pays for batches only when it has them
    for (size_t i = 0; i < rays.size(); ++i) {
      if (tracer_->missed(rays[i].ray, firstHits_[i], out[i])) continue;
      ShadingContext ctx(tracer_->scene(), *tracer_, rays[i].key, rays[i].ray.time);
      ctx.recordInto(rays[i].records);
      tracer_->along(ctx, rays[i].ray, &firstHits_[i], out[i], {}, &rays[i]);
    }
    return;
  }
  const std::span<ShadingContext> contexts = tracer_->cameraContexts(rays);
  tracer_->shadeFirstLayers(rays, firstHits_, contexts);
  for (size_t i = 0; i < rays.size(); ++i)
    if (!tracer_->missed(rays[i].ray, firstHits_[i], out[i]))
      tracer_->along(contexts[i], rays[i].ray, &firstHits_[i], out[i], tracer_->shadedLayers(i), &rays[i]);
}

void CameraRayTracer::findSurfacesBehind(std::span<const CameraRay> rays, std::span<RaySample> out) {
  for (size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i].ray;
    if (!std::isfinite(out[i].depth) || !(r.depthPerT > 0)) continue;
    const float t = out[i].depth / r.depthPerT;
    RTCRayHit rh = makeRayHit(r.origin, r.direction, t + std::fmax(1e-5f * t, 1e-6f), r.tfar, r.time, shading::kSeenByRays);
    tracer_->nearestHit(rh);
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) out[i].behind = rh.ray.tfar * r.depthPerT;
  }
}

}  // namespace ribfarm::render
