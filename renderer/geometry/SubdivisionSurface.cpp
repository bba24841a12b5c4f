#include "renderer/geometry/SubdivisionSurface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "renderer/geometry/VectorTransforms.h"
#include "renderer/rib/ArgumentViews.h"
#include "renderer/rib/PrimitiveCounts.h"

namespace ribfarm::geometry {
namespace {

// RenderMan calls a crease of sharpness 10 or more infinitely sharp.
float embreeWeight(float sharpness) {
  return sharpness >= 10 ? std::numeric_limits<float>::infinity() : std::fmax(sharpness, 0.f);
}

template <class T>
void setBuffer(RTCGeometry g, RTCBufferType type, unsigned slot, RTCFormat format, const std::vector<T>& data, size_t elementSize,
               size_t count) {
  if (count == 0) return;
  void* dst = rtcSetNewGeometryBuffer(g, type, slot, format, elementSize, count);
  std::memcpy(dst, data.data(), elementSize * count);
}

}  // namespace

SubdivisionSurface::SubdivisionSurface(Topology topology, std::vector<Vec3f> positions, std::vector<Vec3f> vertexColors,
                                       std::vector<float> edgeLevels)
    : topology_(std::move(topology)),
      positions_(std::move(positions)),
      vertexColors_(std::move(vertexColors)),
      edgeLevels_(std::move(edgeLevels)) {}

SubdivisionSurface::~SubdivisionSurface() {
  if (geometry_) rtcReleaseGeometry(geometry_);
}

unsigned SubdivisionSurface::attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) {
  const SubdivisionSurface* self = this;
  return attachSteps(device, scene, toScene, std::span(&self, 1), {MotionBlend{}});
}

bool SubdivisionSurface::sameTopology(const Shape& other) const {
  const auto* o = dynamic_cast<const SubdivisionSurface*>(&other);
  return o && o->positions_.size() == positions_.size() && o->topology_.faces == topology_.faces &&
         o->topology_.indices == topology_.indices;
}

unsigned SubdivisionSurface::attachDeforming(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                                             std::span<const Shape* const> samples, const MotionSteps& steps) {
  std::vector<const SubdivisionSurface*> meshes;
  for (const Shape* s : samples) meshes.push_back(static_cast<const SubdivisionSurface*>(s));
  return attachSteps(device, scene, toScene, meshes, steps);
}

unsigned SubdivisionSurface::attachSteps(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                                         std::span<const SubdivisionSurface* const> samples, const MotionSteps& steps) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SUBDIVISION);
  rtcSetGeometryTimeStepCount(g, unsigned(steps.size()));
  // Vertices padded to 16 bytes with every lane set: the subdivision kernels load and check
  // all four floats, and an uninitialised pad can read as NaN.
  std::vector<std::array<float, 4>> world(positions_.size());
  for (size_t step = 0; step < steps.size(); ++step) {
    const MotionBlend& b = steps[step];
    for (size_t i = 0; i < positions_.size(); ++i) {
      Vec3f w = transformPoint(toScene, samples[b.a]->positions_[i] * (1 - b.weight) + samples[b.b]->positions_[i] * b.weight);
      // Embree's subdivision kernels abort on a non-finite vertex: such a mesh is not drawn.
      if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) {
        rtcReleaseGeometry(g);
        return RTC_INVALID_GEOMETRY_ID;
      }
      world[i] = {w.x, w.y, w.z, 0.f};
    }
    setBuffer(g, RTC_BUFFER_TYPE_VERTEX, unsigned(step), RTC_FORMAT_FLOAT3, world, sizeof(world[0]), world.size());
  }
  timeSteps_ = unsigned(steps.size());
  setBuffer(g, RTC_BUFFER_TYPE_FACE, 0, RTC_FORMAT_UINT, topology_.faces, sizeof(unsigned), topology_.faces.size());
  setBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, topology_.indices, sizeof(unsigned), topology_.indices.size());
  setBuffer(g, RTC_BUFFER_TYPE_EDGE_CREASE_INDEX, 0, RTC_FORMAT_UINT2, topology_.creaseEdges, 2 * sizeof(unsigned),
            topology_.creaseWeights.size());
  setBuffer(g, RTC_BUFFER_TYPE_EDGE_CREASE_WEIGHT, 0, RTC_FORMAT_FLOAT, topology_.creaseWeights, sizeof(float),
            topology_.creaseWeights.size());
  setBuffer(g, RTC_BUFFER_TYPE_VERTEX_CREASE_INDEX, 0, RTC_FORMAT_UINT, topology_.cornerVertices, sizeof(unsigned),
            topology_.cornerVertices.size());
  setBuffer(g, RTC_BUFFER_TYPE_VERTEX_CREASE_WEIGHT, 0, RTC_FORMAT_FLOAT, topology_.cornerWeights, sizeof(float),
            topology_.cornerWeights.size());
  if (edgeLevels_.size() == topology_.indices.size())
    setBuffer(g, RTC_BUFFER_TYPE_LEVEL, 0, RTC_FORMAT_FLOAT, edgeLevels_, sizeof(float), edgeLevels_.size());
  setBuffer(g, RTC_BUFFER_TYPE_HOLE, 0, RTC_FORMAT_UINT, topology_.holes, sizeof(unsigned), topology_.holes.size());
  if (!vertexColors_.empty()) {
    std::vector<std::array<float, 4>> colors(vertexColors_.size());
    for (size_t i = 0; i < colors.size(); ++i) colors[i] = {vertexColors_[i].x, vertexColors_[i].y, vertexColors_[i].z, 0.f};
    rtcSetGeometryVertexAttributeCount(g, 1);
    setBuffer(g, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE, 0, RTC_FORMAT_FLOAT3, colors, sizeof(colors[0]), colors.size());
  }
  // Without "interpolateboundary" RenderMan leaves the faces on the boundary out.
  rtcSetGeometrySubdivisionMode(g, 0, topology_.interpolateBoundary ? RTC_SUBDIVISION_MODE_SMOOTH_BOUNDARY
                                                                    : RTC_SUBDIVISION_MODE_NO_BOUNDARY);
  rtcCommitGeometry(g);
  unsigned id = rtcAttachGeometry(scene, g);
  geometry_ = g;  // our reference, released with the shape
  return id;
}

void SubdivisionSurface::limit(unsigned face, float u, float v, Vec3f& P, Vec3f& dPdu, Vec3f& dPdv, unsigned timeStep) const {
  RTCInterpolateArguments args{};
  args.geometry = geometry_;
  args.primID = face;
  args.u = u;
  args.v = v;
  args.bufferType = RTC_BUFFER_TYPE_VERTEX;
  args.bufferSlot = timeStep;
  args.P = &P.x;
  args.dPdu = &dPdu.x;
  args.dPdv = &dPdv.x;
  args.valueCount = 3;
  rtcInterpolate(&args);
}

Vec3f SubdivisionSurface::limitColor(unsigned face, float u, float v) const {
  float c[3];
  rtcInterpolate0(geometry_, face, u, v, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE, 0, c, 3);
  return {c[0], c[1], c[2]};
}

void SubdivisionSurface::surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds) const {
  // The limit surface at the time steps around the ray's time, blended as Embree blends them.
  auto at = [&](unsigned slot, Vec3f& P, Vec3f& dPdu, Vec3f& dPdv) { limit(hit.primID, hit.u, hit.v, P, dPdu, dPdv, slot); };
  if (timeSteps_ == 1) {
    at(0, out.P, out.dPdu, out.dPdv);
  } else {
    const float x = std::clamp(hit.time, 0.f, 1.f) * float(timeSteps_ - 1);
    const unsigned k = std::min(unsigned(x), timeSteps_ - 2);
    const float w = x - float(k);
    Vec3f P0, dPdu0, dPdv0, P1, dPdu1, dPdv1;
    at(k, P0, dPdu0, dPdv0);
    at(k + 1, P1, dPdu1, dPdv1);
    out.P = P0 * (1 - w) + P1 * w;
    out.dPdu = dPdu0 * (1 - w) + dPdu1 * w;
    out.dPdv = dPdv0 * (1 - w) + dPdv1 * w;
  }
  Vec3f n = cross(out.dPdu, out.dPdv);
  out.Ng = length(n) > 0 ? normalize(n) : normalize(hit.Ng);
  out.N = out.Ng;
  out.u = hit.u;
  out.v = hit.v;
  out.s = hit.u;
  out.t = hit.v;
  if (!vertexColors_.empty()) {
    float c[3];
    rtcInterpolate0(geometry_, hit.primID, hit.u, hit.v, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE, 0, c, 3);
    out.Cs = {c[0], c[1], c[2]};
    out.hasCs = true;
  }
}

// Segments for the edge from each face corner to the next (the index order), from the edge's
// control points on the image.
std::vector<float> edgeLevels(const SubdivisionSurface::Topology& t, const std::vector<Vec3f>& positions,
                              const Tessellation& tessellation) {
  std::vector<float> levels;
  levels.reserve(t.indices.size());
  size_t first = 0;
  for (unsigned n : t.faces) {
    for (unsigned k = 0; k < n && first + n <= t.indices.size(); ++k) {
      const unsigned a = t.indices[first + k], b = t.indices[first + (k + 1) % n];
      const std::array<Vec3f, 2> ends{positions[std::min(a, b)], positions[std::max(a, b)]};
      levels.push_back(float(tessellation.segments(ends, 1)));
    }
    first += n;
  }
  return levels;
}

std::unique_ptr<Shape> makeSubdivisionMesh(const rib::Request& r, const state::Attributes& attributes,
                                           const rib::DiagnosticSink& sink, const Tessellation* tessellation) {
  auto fail = [&](std::string why) -> std::unique_ptr<Shape> {
    rib::report(sink, r, rib::ErrorCode::Consistency, rib::Severity::Error, std::move(why) + "; primitive skipped");
    return nullptr;
  };
  std::string why;
  auto counts = rib::primitiveCounts(r, {}, &why);
  if (!counts) return fail(why);
  const auto mesh = r.arg<rib::SubdivisionMeshArgs>();
  if (mesh.scheme() != "catmull-clark")
    rib::report(sink, r, rib::ErrorCode::Unimplement, rib::Severity::Warning,
                "scheme \"" + mesh.scheme() + "\" is rendered as catmull-clark");
  const rib::Parameter* P = r.param("P");
  if (!P || !P->floats() || P->floats()->size() < counts->vertex * 3) return fail("needs \"P\" for every vertex");
  SubdivisionSurface::Topology t;
  for (int32_t n : mesh.nvertices()) t.faces.push_back(unsigned(n));
  for (int32_t v : mesh.vertices()) t.indices.push_back(unsigned(v));
  if (mesh.full()) {
    const rib::StringArray& tags = mesh.tags();
    const rib::IntArray& nargs = mesh.nargs();
    const rib::IntArray& ints = mesh.intargs();
    const rib::FloatArray& floats = mesh.floatargs();
    size_t ia = 0, fa = 0;
    for (size_t k = 0; k < tags.size() && 2 * k + 1 < nargs.size(); ++k) {
      size_t ni = size_t(std::max(nargs[2 * k], 0)), nf = size_t(std::max(nargs[2 * k + 1], 0));
      if (ia + ni > ints.size() || fa + nf > floats.size()) return fail("tag arguments run past the argument arrays");
      const std::string& tag = tags[k];
      if (tag == "crease" && ni >= 2) {
        for (size_t e = 0; e + 1 < ni; ++e) {
          t.creaseEdges.insert(t.creaseEdges.end(), {unsigned(ints[ia + e]), unsigned(ints[ia + e + 1])});
          t.creaseWeights.push_back(embreeWeight(nf ? floats[fa + std::min(e, nf - 1)] : 10));
        }
      } else if (tag == "corner") {
        for (size_t e = 0; e < ni; ++e) {
          t.cornerVertices.push_back(unsigned(ints[ia + e]));
          t.cornerWeights.push_back(embreeWeight(nf ? floats[fa + std::min(e, nf - 1)] : 10));
        }
      } else if (tag == "hole") {
        for (size_t e = 0; e < ni; ++e) t.holes.push_back(unsigned(ints[ia + e]));
      } else if (tag == "interpolateboundary") {
        t.interpolateBoundary = true;
      } else {
        rib::report(sink, r, rib::ErrorCode::Unimplement, rib::Severity::Warning, "tag \"" + tag + "\" is ignored");
      }
      ia += ni;
      fa += nf;
    }
  }
  for (unsigned v : t.cornerVertices)
    if (v >= counts->vertex) return fail("a corner names vertex " + std::to_string(v) + " of " + std::to_string(counts->vertex));
  for (unsigned v : t.creaseEdges)
    if (v >= counts->vertex) return fail("a crease names vertex " + std::to_string(v) + " of " + std::to_string(counts->vertex));
  const rib::FloatArray& p = *P->floats();
  for (size_t i = 0; i < counts->vertex * 3; ++i)
    if (!std::isfinite(p[i])) return fail("\"P\" has a value that is not a finite number");
  std::vector<Vec3f> positions(counts->vertex);
  for (size_t i = 0; i < positions.size(); ++i) positions[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
  std::vector<Vec3f> colors;
  if (const rib::Parameter* cs = r.param("Cs"); cs && cs->floats() && attributes.color.size() == 3 &&
                                                (cs->decl.storageClass == rib::StorageClass::Vertex ||
                                                 cs->decl.storageClass == rib::StorageClass::Varying) &&
                                                cs->floats()->size() >= counts->vertex * 3) {
    const rib::FloatArray& c = *cs->floats();
    colors.resize(counts->vertex);
    for (size_t i = 0; i < colors.size(); ++i) colors[i] = {c[3 * i], c[3 * i + 1], c[3 * i + 2]};
  }
  std::vector<float> levels = tessellation ? edgeLevels(t, positions, *tessellation) : std::vector<float>{};
  return std::make_unique<SubdivisionSurface>(std::move(t), std::move(positions), std::move(colors), std::move(levels));
}

}  // namespace ribfarm::geometry
