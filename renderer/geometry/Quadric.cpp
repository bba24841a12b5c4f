// The RISpec quadrics as Embree user geometry. The shape keeps its object-to-scene matrix
// and intersects in object space, in double precision, with the ray moved near the surface
// first; hits are reported in scene space (Shape.h). Under deformation motion blur the
// arguments (radius, heights, sweep...) are interpolated to each ray's time.
#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/core/Color.h"
#include "renderer/geometry/QuadricSurface.h"
#include "renderer/geometry/QuadricVariables.h"
#include "renderer/geometry/Shape.h"
#include "renderer/geometry/VectorTransforms.h"

namespace ribfarm::geometry {

using core::rgb;

namespace {

Vec3d objectVector(const state::Matrix4& m, double x, double y, double z) {
  return {x * m(0, 0) + y * m(1, 0) + z * m(2, 0), x * m(0, 1) + y * m(1, 1) + z * m(2, 1),
          x * m(0, 2) + y * m(1, 2) + z * m(2, 2)};
}

class Quadric final : public Shape {
 public:
  Quadric(std::unique_ptr<QuadricSurface> surface, std::vector<QuadricVariable> variables,
          const state::Attributes& attributes, const rib::Request& request, rib::DiagnosticSink sink)
      : surface_(std::move(surface)),
        kind_(request.id),
        arguments_(quadricArguments(request)),
        variables_(std::move(variables)),
        color_(rgb(attributes.color)),
        opacity_(rgb(attributes.opacity)),
        where_(request.where),
        request_(request.name()),
        sink_(std::move(sink)) {
    // The variables with their own SurfaceHit fields, when they have the components needed.
    const struct {
      const char* name;
      int components;
      const QuadricVariable** slot;
    } standard[] = {{"Cs", 1, &cs_}, {"Os", 1, &os_}, {"N", 3, &n_}, {"st", 2, &st_}, {"s", 1, &s_}, {"t", 1, &t_}};
    for (const QuadricVariable& v : variables_)
      for (const auto& entry : standard)
        if (v.name == entry.name && v.components >= entry.components) *entry.slot = &v;
  }

  // The shape must outlive the geometry: Embree calls back with `this` as user data.
  unsigned attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) override;
  bool canDeform() const override { return true; }
  bool sameTopology(const Shape& other) const override {
    const auto* o = dynamic_cast<const Quadric*>(&other);
    return o && o->kind_ == kind_;
  }
  unsigned attachDeforming(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                           std::span<const Shape* const> samples, const MotionSteps& steps) override;
  void surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds needs) const override;
  SurfaceNeeds sameEverywhere() const override { return cs_ || os_ ? 0 : kNeedsColors; }

 private:
  struct Candidate {
    float t, u, v;
    Vec3f Ng;
  };
  // Calls accept(candidate) for the hits on a scene-space ray within its [tnear, tfar], nearest
  // first, until it returns true.
  template <class Accept>
  void hits(const RTCRay& ray, Accept&& accept) const;
  // Offers every active lane's hits to Embree's filter functions; `commit` records the first
  // one they accept.
  template <class Args, class Commit>
  static void trace(const Args* args, RTCRayN* rays, void (*filter)(const Args*, const RTCFilterFunctionNArguments*),
                    Commit&& commit);
  // The surface at ray time `time` in [0, 1]: the one surface, or under deformation the
  // arguments interpolated between the time steps around it, made into `made`.
  const QuadricSurface& surfaceAt(float time, std::unique_ptr<QuadricSurface>& made) const;
  // Attaches the geometry within the object-space `box` {xmin, ymin, zmin, xmax, ymax, zmax}.
  unsigned attachWithin(RTCDevice device, RTCScene scene, const state::Matrix4& toScene, const std::array<double, 6>& box);
  static void bounds(const RTCBoundsFunctionArguments* args);
  static void intersect(const RTCIntersectFunctionNArguments* args);
  static void occluded(const RTCOccludedFunctionNArguments* args);
  void report(const std::string& message) const;

  std::unique_ptr<QuadricSurface> surface_;
  rib::RequestId kind_;
  std::vector<float> arguments_;                   // the request's (quadricArguments)
  std::vector<std::vector<float>> stepArguments_;  // deforming: the arguments at each even time step
  std::vector<QuadricVariable> variables_;
  const QuadricVariable *cs_ = nullptr, *os_ = nullptr, *n_ = nullptr, *st_ = nullptr, *s_ = nullptr, *t_ = nullptr;
  Vec3f color_, opacity_;
  rib::SourceLocation where_;
  std::string request_;
  rib::DiagnosticSink sink_;
  // Set by attach.
  state::Matrix4 toScene_, toObject_;
  Vec3d centre_;  // of the object-space bounds
  RTCBounds sceneBounds_{};
};

void Quadric::report(const std::string& message) const {
  rib::report(sink_, where_, request_, rib::ErrorCode::Math, rib::Severity::Error, message);
}

unsigned Quadric::attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) {
  if (surface_->degenerate()) return RTC_INVALID_GEOMETRY_ID;
  return attachWithin(device, scene, toScene, surface_->bounds());
}

unsigned Quadric::attachDeforming(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                                  std::span<const Shape* const> samples, const MotionSteps& steps) {
  std::vector<std::vector<float>> sampleArguments;
  for (const Shape* s : samples) sampleArguments.push_back(static_cast<const Quadric*>(s)->arguments_);
  for (const std::vector<float>& a : sampleArguments)
    if (a.size() != arguments_.size()) return attach(device, scene, toScene);
  stepArguments_.clear();
  for (const MotionBlend& b : steps) {
    std::vector<float> a(arguments_.size());
    for (size_t k = 0; k < a.size(); ++k)
      a[k] = sampleArguments[b.a][k] * (1 - b.weight) + sampleArguments[b.b][k] * b.weight;
    stepArguments_.push_back(std::move(a));
  }
  // One box for the whole shutter: the union of the surface's boxes at every step and at
  // times between them (the bounds follow the arguments smoothly), widened a little.
  constexpr int kBetween = 8;
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> box{inf, inf, inf, -inf, -inf, -inf};
  const int n = int(steps.size());
  for (int i = 0; i <= (n - 1) * kBetween; ++i) {
    std::unique_ptr<QuadricSurface> made;
    const QuadricSurface& s = surfaceAt(float(i) / float((n - 1) * kBetween), made);
    if (s.degenerate()) continue;
    const std::array<double, 6> b = s.bounds();
    for (size_t k = 0; k < 3; ++k) {
      box[k] = std::min(box[k], b[k]);
      box[k + 3] = std::max(box[k + 3], b[k + 3]);
    }
  }
  if (!(box[0] <= box[3])) {  // degenerate throughout
    stepArguments_.clear();
    return RTC_INVALID_GEOMETRY_ID;
  }
  const double margin = 1e-3 * std::max({box[3] - box[0], box[4] - box[1], box[5] - box[2]});
  for (size_t k = 0; k < 3; ++k) {
    box[k] -= margin;
    box[k + 3] += margin;
  }
  return attachWithin(device, scene, toScene, box);
}

const QuadricSurface& Quadric::surfaceAt(float time, std::unique_ptr<QuadricSurface>& made) const {
  if (stepArguments_.size() < 2) return *surface_;
  const float x = std::clamp(time, 0.f, 1.f) * float(stepArguments_.size() - 1);
  const size_t k = std::min(size_t(x), stepArguments_.size() - 2);
  const float w = x - float(k);
  std::vector<float> a(arguments_.size());
  for (size_t i = 0; i < a.size(); ++i) a[i] = stepArguments_[k][i] * (1 - w) + stepArguments_[k + 1][i] * w;
  made = makeQuadricSurface(kind_, a);
  return *made;
}

unsigned Quadric::attachWithin(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                               const std::array<double, 6>& box) {
  std::optional<state::Matrix4> inverse = toScene.inverse();
  if (!inverse) {
    report("the transform is singular; skipped");
    return RTC_INVALID_GEOMETRY_ID;
  }
  toScene_ = toScene;
  toObject_ = *inverse;
  centre_ = {(box[0] + box[3]) / 2, (box[1] + box[4]) / 2, (box[2] + box[5]) / 2};
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> scene6{inf, inf, inf, -inf, -inf, -inf};
  for (int corner = 0; corner < 8; ++corner) {
    state::Point3 p = toScene.transformPoint(
        {box[corner & 1 ? 3 : 0], box[corner & 2 ? 4 : 1], box[corner & 4 ? 5 : 2]});
    const double c[3] = {p.x, p.y, p.z};
    for (size_t k = 0; k < 3; ++k) {
      scene6[k] = std::min(scene6[k], c[k]);
      scene6[k + 3] = std::max(scene6[k + 3], c[k]);
    }
  }
  for (double b : scene6)
    if (!std::isfinite(b)) {
      report("the transformed bounds are not finite; skipped");
      return RTC_INVALID_GEOMETRY_ID;
    }
  // Rounded outward so that the float box still contains the double one.
  auto down = [](double x) { return std::nextafter(float(x), -std::numeric_limits<float>::infinity()); };
  auto up = [](double x) { return std::nextafter(float(x), std::numeric_limits<float>::infinity()); };
  sceneBounds_ = {down(scene6[0]), down(scene6[1]), down(scene6[2]), 0,
                  up(scene6[3]),   up(scene6[4]),   up(scene6[5]),   0};

  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  if (!geometry) {
    report("Embree could not create the geometry; skipped");
    return RTC_INVALID_GEOMETRY_ID;
  }
  rtcSetGeometryUserPrimitiveCount(geometry, 1);
  rtcSetGeometryUserData(geometry, this);
  rtcSetGeometryBoundsFunction(geometry, &Quadric::bounds, nullptr);
  rtcSetGeometryIntersectFunction(geometry, &Quadric::intersect);
  rtcSetGeometryOccludedFunction(geometry, &Quadric::occluded);
  rtcCommitGeometry(geometry);
  unsigned id = rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  return id;
}

template <class Accept>
void Quadric::hits(const RTCRay& ray, Accept&& accept) const {
  const double tnear = ray.tnear, tfar = ray.tfar;
  state::Point3 origin = toObject_.transformPoint({ray.org_x, ray.org_y, ray.org_z});
  Vec3d o{origin.x, origin.y, origin.z}, d = objectVector(toObject_, ray.dir_x, ray.dir_y, ray.dir_z);
  const double length = std::sqrt(dot(d, d));
  if (!(length > 0) || !std::isfinite(length) || !std::isfinite(dot(o, o)) || !(tnear <= tfar)) return;
  d = d * (1 / length);
  // Solving from the ray's closest approach to the shape's centre keeps the coefficients
  // small when the origin is far away (huge coordinates, a 2000-unit sky dome seen from its
  // centre is fine either way). The object-space distance s from there maps back to the
  // caller's t = (s + shift) / length, the ray's direction being unnormalised.
  const double shift = dot(centre_ - o, d);
  const ObjectRay objectRay{o + d * shift, d};
  std::unique_ptr<QuadricSurface> made;
  const QuadricSurface& surface = surfaceAt(ray.time, made);
  if (surface.degenerate()) return;
  double s[4];
  const int n = surface.roots(objectRay, tnear * length - shift, tfar * length - shift, s);
  for (int i = 0; i < n; ++i) {
    std::optional<QuadricUV> uv = surface.locate(objectRay.o + d * s[i]);
    if (!uv) continue;
    const double t = (s[i] + shift) / length;
    if (!(t >= tnear && t <= tfar)) continue;  // moved out by the rounding of the shift
    Vec3f Ng = transformNormal(toObject_, toFloat(surface.frame(uv->u, uv->v).N));
    if (accept(Candidate{float(t), float(uv->u), float(uv->v), Ng})) return;
  }
}

template <class Args, class Commit>
void Quadric::trace(const Args* args, RTCRayN* rays, void (*filter)(const Args*, const RTCFilterFunctionNArguments*),
                    Commit&& commit) {
  const auto* self = static_cast<const Quadric*>(args->geometryUserPtr);
  for (unsigned lane = 0; lane < args->N; ++lane) {
    if (args->valid[lane] != -1) continue;
    // A single ray is filtered in place, since filters may read data stored past the
    // RTCRay; a packet lane through a copy.
    RTCRay copy = rtcGetRayFromRayN(rays, args->N, lane);
    RTCRay& ray = args->N == 1 ? *reinterpret_cast<RTCRay*>(rays) : copy;
    self->hits(ray, [&](const Candidate& c) {
      RTCHit hit{};
      hit.Ng_x = c.Ng.x;
      hit.Ng_y = c.Ng.y;
      hit.Ng_z = c.Ng.z;
      hit.u = c.u;
      hit.v = c.v;
      hit.primID = args->primID;
      hit.geomID = args->geomID;
      for (unsigned l = 0; l < RTC_MAX_INSTANCE_LEVEL_COUNT; ++l) hit.instID[l] = args->context->instID[l];
      int valid = -1;
      const float previous = ray.tfar;
      ray.tfar = c.t;  // filters read the hit distance from the ray
      RTCFilterFunctionNArguments f{&valid,
                                    args->geometryUserPtr,
                                    args->context,
                                    reinterpret_cast<RTCRayN*>(&ray),
                                    reinterpret_cast<RTCHitN*>(&hit),
                                    1};
      filter(args, &f);
      ray.tfar = previous;
      if (valid != -1) return false;
      commit(lane, c.t, hit);
      return true;
    });
  }
}

void Quadric::bounds(const RTCBoundsFunctionArguments* args) {
  *args->bounds_o = static_cast<const Quadric*>(args->geometryUserPtr)->sceneBounds_;
}

void Quadric::intersect(const RTCIntersectFunctionNArguments* args) {
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  trace(args, rays, &rtcFilterIntersection, [&](unsigned lane, float t, const RTCHit& hit) {
    RTCRayN_tfar(rays, args->N, lane) = t;
    rtcCopyHitToHitN(hits, &hit, args->N, lane);
  });
}

void Quadric::occluded(const RTCOccludedFunctionNArguments* args) {
  trace(args, args->ray, &rtcFilterOcclusion, [&](unsigned lane, float, const RTCHit&) {
    RTCRayN_tfar(args->ray, args->N, lane) = -std::numeric_limits<float>::infinity();
  });
}

void Quadric::surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds needs) const {
  const float u = hit.u, v = hit.v;
  std::unique_ptr<QuadricSurface> made;
  QuadricFrame f = surfaceAt(hit.time, made).frame(u, v);
  state::Point3 P = toScene_.transformPoint({f.P.x, f.P.y, f.P.z});
  out.P = {float(P.x), float(P.y), float(P.z)};
  out.Ng = normalize(transformNormal(toObject_, toFloat(f.N)));
  out.dPdu = transformVector(toScene_, toFloat(f.dPdu));
  out.dPdv = transformVector(toScene_, toFloat(f.dPdv));
  out.u = u;
  out.v = v;

  std::vector<float> value;
  auto at = [&](const QuadricVariable* var) {
    value.resize(size_t(var->components));
    var->evaluate(u, v, value.data());
    return value.data();
  };
  out.N = out.Ng;
  if (n_) {
    const float* n = at(n_);
    Vec3f N = normalize(transformNormal(toObject_, Vec3f{n[0], n[1], n[2]}));
    if (N != Vec3f{}) out.N = N;  // a zero "N" has no direction
  }
  out.s = st_ ? at(st_)[0] : s_ ? at(s_)[0] : u;
  out.t = st_ ? at(st_)[1] : t_ ? at(t_)[0] : v;
  out.hasCs = cs_ != nullptr;
  out.hasOs = os_ != nullptr;
  out.Cs = cs_ ? rgb(at(cs_), size_t(cs_->components)) : color_;
  out.Os = os_ ? rgb(at(os_), size_t(os_->components)) : opacity_;

  out.variables.clear();
  if (!(needs & kNeedsVariables)) return;
  for (const QuadricVariable& var : variables_) {
    if (&var == cs_ || &var == os_ || &var == n_ || &var == st_ || &var == s_ || &var == t_) continue;
    HitVariable h{&var.name, std::vector<float>(size_t(var.components))};
    var.evaluate(u, v, h.values.data());
    out.variables.push_back(std::move(h));
  }
}

}  // namespace

std::unique_ptr<Shape> makeQuadric(const rib::Request& request, const state::Attributes& attributes,
                                   const rib::DiagnosticSink& sink) {
  std::unique_ptr<QuadricSurface> surface = makeQuadricSurface(request);
  if (!surface) {
    rib::report(sink, request, rib::ErrorCode::Bug, rib::Severity::Error, "not a quadric");
    return nullptr;
  }
  return std::make_unique<Quadric>(std::move(surface),
                                   readQuadricVariables(request, int(attributes.color.size()), sink), attributes,
                                   request, sink);
}

}  // namespace ribfarm::geometry
