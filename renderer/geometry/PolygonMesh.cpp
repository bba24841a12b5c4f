#include "renderer/geometry/PolygonMesh.h"

#include <cmath>
#include <span>

#include "renderer/core/Color.h"
#include "renderer/geometry/PolygonTriangulation.h"
#include "renderer/geometry/VectorTransforms.h"
#include "renderer/rib/ArgumentViews.h"
#include "renderer/rib/PrimitiveCounts.h"

namespace ribfarm::geometry {
namespace {

using rib::StorageClass;

void report(const rib::DiagnosticSink& sink, const rib::Request& r, rib::ErrorCode code, std::string message) {
  rib::report(sink, r, code, rib::Severity::Error, std::move(message) + "; primitive skipped");
}

// The faces of a polygon request, or nullopt with the reason in `why`.
std::optional<PolygonFaces> polygonFaces(const rib::Request& r, size_t vertexCount, std::string* why) {
  // Each request as loops per face, corners per loop and the corners' vertices (none:
  // corner i is vertex i).
  std::vector<int32_t> loopsPerFace;
  std::span<const int32_t> loopSizes, verts;
  int32_t polygonSize = int32_t(vertexCount);
  switch (r.id) {
    case rib::RequestId::Polygon:
      loopsPerFace = {1};
      loopSizes = {&polygonSize, 1};
      break;
    case rib::RequestId::GeneralPolygon:
      loopSizes = r.arg<rib::GeneralPolygonArgs>().nvertices();
      loopsPerFace = {int32_t(loopSizes.size())};
      break;
    case rib::RequestId::PointsPolygons: {
      const auto p = r.arg<rib::PointsPolygonsArgs>();
      loopsPerFace.assign(p.nvertices().size(), 1);
      loopSizes = p.nvertices();
      verts = p.vertices();
      break;
    }
    case rib::RequestId::PointsGeneralPolygons: {
      const auto p = r.arg<rib::PointsGeneralPolygonsArgs>();
      loopsPerFace = p.nloops();
      loopSizes = p.nvertices();
      verts = p.vertices();
      break;
    }
    default:
      *why = "not a polygon request";
      return std::nullopt;
  }
  PolygonFaces f;
  f.faceLoops.reserve(loopsPerFace.size() + 1);
  f.loopCorners.reserve(loopSizes.size() + 1);
  size_t loops = 0, corners = 0;
  for (int32_t n : loopsPerFace) {
    if (n < 0) break;
    loops += size_t(n);
    f.faceLoops.push_back(uint32_t(loops));
  }
  for (int32_t n : loopSizes) {
    if (n < 0) break;
    corners += size_t(n);
    f.loopCorners.push_back(uint32_t(corners));
  }
  if (f.faceLoops.size() != loopsPerFace.size() + 1 || f.loopCorners.size() != loopSizes.size() + 1) {
    *why = "negative loop or vertex count";
    return std::nullopt;
  }
  if (corners > UINT32_MAX) {
    *why = "more than 2^32 face corners";
    return std::nullopt;
  }
  if (loops != loopSizes.size()) {
    *why = "the loop counts add up to " + std::to_string(loops) + " loops but " + std::to_string(loopSizes.size()) +
           " are given";
    return std::nullopt;
  }
  if (verts.empty() ? corners != vertexCount : corners != verts.size()) {
    *why = "the vertex counts add up to " + std::to_string(corners) + " but " +
           std::to_string(verts.empty() ? vertexCount : verts.size()) + " are given";
    return std::nullopt;
  }
  f.cornerVertex.resize(corners);
  for (size_t c = 0; c < corners; ++c) {
    int64_t v = verts.empty() ? int64_t(c) : verts[c];
    if (v < 0 || size_t(v) >= vertexCount) {
      *why = "vertex index " + std::to_string(v) + " is outside the " + std::to_string(vertexCount) + " vertices";
      return std::nullopt;
    }
    f.cornerVertex[c] = uint32_t(v);
  }
  return f;
}

// RISpec's polygon normal, (P1-P0) x (P2-P1) at the first corner of the outer loop that is
// not degenerate (sides not parallel to a millionth of a radian); zero when there is none.
Vec3f firstCornerNormal(std::span<const Vec3f> loop) {
  size_t n = loop.size();
  for (size_t i = 0; i < n; ++i) {
    Vec3f a = loop[i], b = loop[(i + 1) % n], c = loop[(i + 2) % n];
    double e1[3] = {double(b.x) - a.x, double(b.y) - a.y, double(b.z) - a.z};
    double e2[3] = {double(c.x) - b.x, double(c.y) - b.y, double(c.z) - b.z};
    double x = e1[1] * e2[2] - e1[2] * e2[1], y = e1[2] * e2[0] - e1[0] * e2[2], z = e1[0] * e2[1] - e1[1] * e2[0];
    double cross2 = x * x + y * y + z * z;
    double sides2 = (e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]) * (e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
    if (cross2 > 1e-12 * sides2 && std::isfinite(cross2)) {
      double l = std::sqrt(cross2);
      return {float(x / l), float(y / l), float(z / l)};
    }
  }
  return {};
}

// Zero area, a sliver below a millionth of a radian, or a vertex at infinity.
bool degenerate(Vec3f p0, Vec3f p1, Vec3f p2) {
  double e1[3] = {double(p1.x) - p0.x, double(p1.y) - p0.y, double(p1.z) - p0.z};
  double e2[3] = {double(p2.x) - p0.x, double(p2.y) - p0.y, double(p2.z) - p0.z};
  double x = e1[1] * e2[2] - e1[2] * e2[1], y = e1[2] * e2[0] - e1[0] * e2[2], z = e1[0] * e2[1] - e1[1] * e2[0];
  double cross2 = x * x + y * y + z * z;
  double sides2 = (e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]) * (e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
  return !(cross2 > 1e-12 * sides2 && std::isfinite(cross2));
}

}  // namespace

PolygonMesh::PolygonMesh(const state::Attributes& attributes, const PolygonFaces& faces,
                         const rib::Parameter& positions, size_t vertexCount, std::vector<MeshVariable> variables)
    : positions_(positions),
      vertexCount_(vertexCount),
      color_(core::rgb(attributes.color.data(), attributes.color.size())),
      opacity_(core::rgb(attributes.opacity.data(), attributes.opacity.size())) {
  for (const MeshVariable& v : variables) {
    const std::string& name = v.param->name;
    if ((name == "N" || name == "Np") && v.components == 3) {
      if (!N_ || name == "N") N_ = v;
    } else if (name == "Cs") {
      Cs_ = v;
    } else if (name == "Os") {
      Os_ = v;
    } else if (name == "s" && v.components == 1) {
      s_ = v;
    } else if (name == "t" && v.components == 1) {
      t_ = v;
    } else if (name == "st" && v.components == 2) {
      st_ = v;
    } else {
      variables_.push_back(v);
    }
  }

  bool perCorner = false;  // whether a variable is read at the triangles' face corners
  for (const MeshVariable& v : variables)
    perCorner = perCorner || v.storageClass == StorageClass::FaceVarying || v.storageClass == StorageClass::FaceVertex;
  // A simple face of n corners and h holes makes n + 2h - 2 triangles.
  size_t corners = faces.cornerVertex.size(), loops = faces.loopCorners.size() - 1, faceCount = faces.faceCount();
  size_t expected = corners + 2 * loops;
  const size_t triangles = expected > 4 * faceCount ? expected - 4 * faceCount : 0;
  triangleFaces_.reserve(triangles);
  indices_.reserve(3 * triangles);
  if (perCorner) triangleCorners_.reserve(triangles);
  faceNormals_.resize(faceCount);
  PolygonTriangulator triangulator;
  std::vector<Vec3f> points;
  std::vector<uint32_t> loopSizes;
  std::vector<CornerTriangle> local;
  for (size_t f = 0; f < faceCount; ++f) {
    uint32_t l0 = faces.faceLoops[f], l1 = faces.faceLoops[f + 1];
    if (l0 == l1) continue;
    uint32_t c0 = faces.loopCorners[l0], c1 = faces.loopCorners[l1];
    points.clear();
    loopSizes.clear();
    for (uint32_t c = c0; c < c1; ++c) points.push_back(objectPosition(faces.cornerVertex[c]));
    for (uint32_t l = l0; l < l1; ++l) loopSizes.push_back(faces.loopCorners[l + 1] - faces.loopCorners[l]);
    faceNormals_[f] = firstCornerNormal(std::span(points).first(loopSizes[0]));
    if (faceNormals_[f] == Vec3f{}) continue;
    local.clear();
    triangulator.triangulate(points, loopSizes, local);
    for (const CornerTriangle& t : local) {
      const std::array<uint32_t, 3> corner{c0 + t[0], c0 + t[1], c0 + t[2]};
      triangleFaces_.push_back(uint32_t(f));
      if (perCorner) triangleCorners_.push_back(corner);
      for (uint32_t c : corner) indices_.push_back(faces.cornerVertex[c]);
    }
  }
  triangleFaces_.shrink_to_fit();
  triangleCorners_.shrink_to_fit();
  indices_.shrink_to_fit();
}

Vec3f PolygonMesh::objectPosition(size_t vertex) const {
  const float* p = positions_.floats()->data();
  if (positions_.name == "Pw") {
    const float* q = p + 4 * vertex;
    return Vec3f{q[0], q[1], q[2]} / q[3];  // w = 0 gives infinities: those triangles are dropped
  }
  return {p[3 * vertex], p[3 * vertex + 1], p[3 * vertex + 2]};
}

std::vector<MeshVariable> PolygonMesh::allVariables() const {
  std::vector<MeshVariable> all;
  for (const std::optional<MeshVariable>& v : {N_, Cs_, Os_, s_, t_, st_})
    if (v) all.push_back(*v);
  all.insert(all.end(), variables_.begin(), variables_.end());
  return all;
}

bool PolygonMesh::prepare(const state::Matrix4& toScene) {
  std::optional<state::Matrix4> inverse = toScene.inverse();
  if (!inverse) return false;  // a singular transform flattens every face
  toObject_ = *inverse;
  vertices_.assign(vertexCount_ + 1, Vec3f{});
  for (size_t v = 0; v < vertexCount_; ++v) vertices_[v] = transformPoint(toScene, objectPosition(v));
  for (Vec3f& n : faceNormals_) n = normalize(transformNormal(toObject_, n));

  const bool perCorner = !triangleCorners_.empty();
  size_t kept = 0;
  for (size_t i = 0; i < triangleFaces_.size(); ++i) {
    const uint32_t* v = &indices_[3 * i];
    if (degenerate(vertices_[v[0]], vertices_[v[1]], vertices_[v[2]]) || faceNormals_[triangleFaces_[i]] == Vec3f{})
      continue;
    triangleFaces_[kept] = triangleFaces_[i];
    if (perCorner) triangleCorners_[kept] = triangleCorners_[i];
    for (int k = 0; k < 3; ++k) indices_[3 * kept + size_t(k)] = v[k];
    ++kept;
  }
  if (kept < triangleFaces_.size()) {
    triangleFaces_.resize(kept);
    indices_.resize(3 * kept);
    if (perCorner) triangleCorners_.resize(kept);
    triangleFaces_.shrink_to_fit();
    triangleCorners_.shrink_to_fit();
    indices_.shrink_to_fit();
  }
  return kept > 0;
}

unsigned PolygonMesh::commit(RTCDevice device, RTCScene scene) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (!geometry) return RTC_INVALID_GEOMETRY_ID;
  if (motionVertices_.empty()) {
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(), 0,
                               sizeof(Vec3f), vertexCount_);
  } else {
    rtcSetGeometryTimeStepCount(geometry, unsigned(motionVertices_.size()));
    for (size_t step = 0; step < motionVertices_.size(); ++step)
      rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, unsigned(step), RTC_FORMAT_FLOAT3,
                                 motionVertices_[step].data(), 0, sizeof(Vec3f), vertexCount_);
  }
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices_.data(), 0,
                             3 * sizeof(uint32_t), triangleFaces_.size());
  if (filter_) {
    rtcSetGeometryUserData(geometry, filterData_);
    rtcSetGeometryIntersectFilterFunction(geometry, filter_);
    rtcSetGeometryOccludedFilterFunction(geometry, filter_);
  }
  rtcCommitGeometry(geometry);
  unsigned id = rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  return id;
}

unsigned PolygonMesh::attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) {
  if (!prepare(toScene)) return RTC_INVALID_GEOMETRY_ID;
  return commit(device, scene);
}

bool PolygonMesh::sameTopology(const Shape& other) const {
  const auto* mesh = dynamic_cast<const PolygonMesh*>(&other);
  return mesh && mesh->vertexCount_ == vertexCount_ && mesh->indices_ == indices_;
}

unsigned PolygonMesh::attachDeforming(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                                      std::span<const Shape* const> samples, const MotionSteps& steps) {
  // Faces are kept or dropped by the first sample's shape; shading uses its normals and
  // variables, and the hit position at the ray's time.
  if (!prepare(toScene)) return RTC_INVALID_GEOMETRY_ID;
  auto position = [&](size_t sample, size_t v) {
    return transformPoint(toScene, static_cast<const PolygonMesh*>(samples[sample])->objectPosition(v));
  };
  motionVertices_.assign(steps.size(), std::vector<Vec3f>(vertexCount_ + 1));
  for (size_t step = 0; step < steps.size(); ++step) {
    const MotionBlend& b = steps[step];
    for (size_t v = 0; v < vertexCount_; ++v)
      motionVertices_[step][v] = position(b.a, v) * (1 - b.weight) + position(b.b, v) * b.weight;
  }
  return commit(device, scene);
}

std::array<float, 3> PolygonMesh::cornerValues(const MeshVariable& var, unsigned prim, int c) const {
  std::array<float, 3> values;
  for (size_t k = 0; k < 3; ++k) {
    size_t element = 0;
    switch (var.storageClass) {
      case StorageClass::Constant: element = 0; break;
      case StorageClass::Uniform: element = triangleFaces_[prim]; break;
      case StorageClass::Varying:
      case StorageClass::Vertex: element = indices_[3 * prim + k]; break;
      case StorageClass::FaceVarying:
      case StorageClass::FaceVertex: element = triangleCorners_[prim][k]; break;
    }
    values[k] = var.value(element, c);
  }
  return values;
}

float PolygonMesh::interpolate(const MeshVariable& var, unsigned prim, int c, float b0, float b1, float b2) const {
  std::array<float, 3> v = cornerValues(var, prim, c);
  return b0 * v[0] + b1 * v[1] + b2 * v[2];
}

Vec3f PolygonMesh::interpolateColor(const MeshVariable& var, unsigned prim, float b0, float b1, float b2) const {
  float c[3];
  int n = std::min(var.components, 3);
  for (int i = 0; i < n; ++i) c[i] = interpolate(var, prim, i, b0, b1, b2);
  return core::rgb(c, size_t(n));
}

// u, v, s, t and P's derivatives along them for a hit at barycentrics (b0, b1, b2) of a
// triangle with edges e1 = P1 - P0, e2 = P2 - P0.
void PolygonMesh::parameters(unsigned prim, float b0, float b1, float b2, Vec3f e1, Vec3f e2, const HitRecord& hit,
                             SurfaceHit& out) const {
  std::optional<std::array<float, 3>> s, t;
  if (st_) {
    s = cornerValues(*st_, prim, 0);
    t = cornerValues(*st_, prim, 1);
  } else {
    if (s_) s = cornerValues(*s_, prim, 0);
    if (t_) t = cornerValues(*t_, prim, 0);
  }
  auto blend = [&](const std::array<float, 3>& x) { return b0 * x[0] + b1 * x[1] + b2 * x[2]; };
  out.u = hit.u;
  out.v = hit.v;
  out.dPdu = e1;
  out.dPdv = e2;
  if (s && t) {
    // Invert the triangle's map from barycentrics to (s, t) to get P's derivatives along them.
    float ds1 = (*s)[1] - (*s)[0], ds2 = (*s)[2] - (*s)[0], dt1 = (*t)[1] - (*t)[0], dt2 = (*t)[2] - (*t)[0];
    float det = ds1 * dt2 - ds2 * dt1;
    if (det != 0 && std::isfinite(1 / det)) {
      out.u = blend(*s);
      out.v = blend(*t);
      out.dPdu = (e1 * dt2 - e2 * dt1) / det;
      out.dPdv = (e2 * ds1 - e1 * ds2) / det;
    }
  }
  out.s = s ? blend(*s) : out.u;
  out.t = t ? blend(*t) : out.v;
}

void PolygonMesh::surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds needs) const {
  unsigned prim = hit.primID;
  if (prim >= triangleFaces_.size()) return;
  float b1 = hit.u, b2 = hit.v, b0 = 1 - b1 - b2;
  if (needs & (kNeedsPosition | kNeedsParameters)) {
    const uint32_t* v = &indices_[3 * size_t(prim)];
    Vec3f p0 = vertices_[v[0]], p1 = vertices_[v[1]], p2 = vertices_[v[2]];
    out.P = motionVertices_.empty() ? b0 * p0 + b1 * p1 + b2 * p2
                                    : hit.origin + hit.direction * hit.tfar;  // deforming: where it was at the ray's time
    if (needs & kNeedsParameters) parameters(prim, b0, b1, b2, p1 - p0, p2 - p0, hit, out);
  }
  if (needs & (kNeedsNg | kNeedsNormal)) {
    out.Ng = faceNormals_[triangleFaces_[prim]];
    if (!motionVertices_.empty()) {
      Vec3f n = normalize(hit.Ng);
      if (std::isfinite(n.x + n.y + n.z) && dot(n, n) > 0) out.Ng = dot(n, out.Ng) < 0 ? -n : n;
    }
  }
  if (needs & kNeedsNormal) {
    out.N = out.Ng;
    if (N_) {
      Vec3f n{interpolate(*N_, prim, 0, b0, b1, b2), interpolate(*N_, prim, 1, b0, b1, b2),
              interpolate(*N_, prim, 2, b0, b1, b2)};
      n = normalize(transformNormal(toObject_, n));
      if (std::isfinite(n.x + n.y + n.z) && dot(n, n) > 0) out.N = n;
    }
  }
  if (needs & kNeedsColors) {
    out.hasCs = Cs_.has_value();
    out.Cs = Cs_ ? interpolateColor(*Cs_, prim, b0, b1, b2) : color_;
    out.hasOs = Os_.has_value();
    out.Os = Os_ ? interpolateColor(*Os_, prim, b0, b1, b2) : opacity_;
  }
  out.variables.clear();
  if (!(needs & kNeedsVariables)) return;
  for (const MeshVariable& var : variables_) {
    HitVariable& hv = out.variables.emplace_back();
    hv.name = &var.param->name;
    hv.values.resize(size_t(var.components));
    for (int c = 0; c < var.components; ++c) hv.values[size_t(c)] = interpolate(var, prim, c, b0, b1, b2);
  }
}

size_t PolygonMesh::memoryBytes() const {
  return sizeof(*this) + triangleFaces_.capacity() * sizeof(uint32_t) +
         triangleCorners_.capacity() * sizeof(std::array<uint32_t, 3>) + indices_.capacity() * sizeof(uint32_t) +
         vertices_.capacity() * sizeof(Vec3f) + faceNormals_.capacity() * sizeof(Vec3f) +
         variables_.capacity() * sizeof(MeshVariable);
}

std::unique_ptr<Shape> makePolygonMesh(const rib::Request& request, const state::Attributes& attributes,
                                       const rib::DiagnosticSink& sink) {
  std::string why;
  std::optional<rib::PrimitiveCounts> counts = rib::primitiveCounts(request, {}, &why);
  if (!counts) {
    report(sink, request, rib::ErrorCode::Consistency, why);
    return nullptr;
  }
  const rib::Parameter* positions = request.param("P");
  int positionComponents = 3;
  if (!positions) {
    positions = request.param("Pw");
    positionComponents = 4;
  }
  if (!positions || !positions->floats() || positions->decl.componentsPerElement() != positionComponents ||
      (positions->decl.storageClass != StorageClass::Vertex && positions->decl.storageClass != StorageClass::Varying)) {
    report(sink, request, rib::ErrorCode::MissingData, "needs vertex positions \"P\" (point) or \"Pw\" (hpoint)");
    return nullptr;
  }
  int colorComponents = attributes.color.empty() ? 3 : int(attributes.color.size());
  std::vector<MeshVariable> variables;
  for (const rib::Parameter& p : request.params) {
    if (!p.declared || p.decl.storage() == rib::Storage::Strings || (!p.floats() && !p.ints())) continue;
    size_t expected = rib::expectedValueCount(p.decl, *counts, colorComponents);
    if (p.size() != expected) {
      report(sink, request, rib::ErrorCode::Consistency,
             std::string(rib::storageClassName(p.decl.storageClass)) + " \"" + p.name + "\" has " +
                 std::to_string(p.size()) + " values where " + std::to_string(expected) + " are needed");
      return nullptr;
    }
    if (p.name == "P" || p.name == "Pw") continue;
    variables.push_back({&p, p.decl.storageClass, p.decl.componentsPerElement(colorComponents)});
  }
  std::optional<PolygonFaces> faces = polygonFaces(request, counts->vertex, &why);
  if (!faces) {
    report(sink, request, rib::ErrorCode::Consistency, why);
    return nullptr;
  }
  return std::make_unique<PolygonMesh>(attributes, *faces, *positions, counts->vertex, std::move(variables));
}

}  // namespace ribfarm::geometry
