// Blobby as a triangle mesh: the field's iso-surface cut by marching tetrahedra over a grid
// of cubes on the blobs' box, each cube split into the six tetrahedra around its main
// diagonal (neighbouring cubes then share their faces' diagonals, so the mesh has no cracks).
// The grid follows the box's size on the image, two pixels a cube at ShadingRate 1 and
// sqrt(ShadingRate) times that at others (Tessellation), with kMinCubes to kMaxCubes along
// the box's longest side and at most kMaxEvaluations of the program in all: memory and time
// stay bounded whatever the matrices. Each vertex, made once for the grid edge it lies on, is
// moved onto the surface along that edge by regula falsi on the field, and its normal is the
// field's gradient.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "renderer/geometry/BlobbyField.h"
#include "renderer/geometry/TessellatedSurface.h"
#include "renderer/rib/ArgumentViews.h"

namespace ribfarm::geometry {
namespace {

constexpr int kMinCubes = 8, kMaxCubes = 128;  // along the box's longest side
constexpr double kMaxEvaluations = double(1 << 27);  // grid points times program length
constexpr int kRefinements = 4;

// The six tetrahedra of a cube (corner bit 0 = x, bit 1 = y, bit 2 = z): the monotone paths
// from corner 0 to corner 7, one for each order of the axes.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra{{
    {0, 1, 3, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 6, 7}, {0, 4, 5, 7}, {0, 1, 5, 7}}};

struct Corner {
  Vec3f p;
  float f;
  uint32_t id;  // the grid point's number: a crossing is made once for the edge it lies on
};

class IsoMesher {
 public:
  IsoMesher(const BlobbyField& field, float cell) : field_(field), cell_(cell) {}

  void tetrahedron(const std::array<Corner, 4>& c) {
    const float T = BlobbyField::kThreshold;
    int inside[4], outside[4], ni = 0, no = 0;
    for (int k = 0; k < 4; ++k) (c[size_t(k)].f > T ? inside[ni++] : outside[no++]) = k;
    if (ni == 0 || no == 0) return;
    Vec3f in{}, out{};
    for (int k = 0; k < ni; ++k) in = in + c[size_t(inside[k])].p;
    for (int k = 0; k < no; ++k) out = out + c[size_t(outside[k])].p;
    const Vec3f outward = out * (1.f / float(no)) - in * (1.f / float(ni));
    auto cross = [&](int a, int b) { return crossing(c[size_t(a)], c[size_t(b)]); };
    if (ni == 1 || no == 1) {
      const int lone = ni == 1 ? inside[0] : outside[0];
      const int* others = ni == 1 ? outside : inside;
      triangle(cross(lone, others[0]), cross(lone, others[1]), cross(lone, others[2]), outward);
    } else {  // two in, two out: a quad around the tetrahedron
      const int q0 = cross(inside[0], outside[0]), q1 = cross(inside[0], outside[1]);
      const int q2 = cross(inside[1], outside[1]), q3 = cross(inside[1], outside[0]);
      triangle(q0, q1, q2, outward);
      triangle(q0, q2, q3, outward);
    }
  }

  rib::FloatArray P, N;
  rib::IntArray vertices;  // three a triangle

 private:
  Vec3f position(int v) const { return {P[size_t(3 * v)], P[size_t(3 * v + 1)], P[size_t(3 * v + 2)]}; }

  // The vertex where the field crosses the threshold between a corner inside and one
  // outside, moved onto the surface by regula falsi; its normal from the field's gradient.
  int crossing(Corner a, Corner b) {
    const uint64_t edge = uint64_t(std::min(a.id, b.id)) << 32 | std::max(a.id, b.id);
    auto [it, made] = vertexOfEdge_.try_emplace(edge, int(P.size() / 3));
    if (!made) return it->second;
    const float T = BlobbyField::kThreshold;
    const Vec3f across = normalize(a.f > T ? b.p - a.p : a.p - b.p);  // from inside to outside
    Vec3f p;
    for (int k = 0;; ++k) {
      const float s = std::clamp((T - a.f) / (b.f - a.f), 0.f, 1.f);
      p = a.p + (b.p - a.p) * s;
      if (k == kRefinements) break;
      const float f = field_.value(p);
      if ((f > T) == (a.f > T)) a.p = p, a.f = f;
      else b.p = p, b.f = f;
    }
    const Vec3f g = field_.gradient(p, cell_ * 0.05f);
    Vec3f normal = dot(g, g) > 0 ? normalize(-g) : across;
    if (!std::isfinite(normal.x + normal.y + normal.z)) normal = across;
    P.insert(P.end(), {p.x, p.y, p.z});
    N.insert(N.end(), {normal.x, normal.y, normal.z});
    return it->second;
  }

  void triangle(int a, int b, int c, Vec3f outward) {
    const Vec3f pa = position(a), pb = position(b), pc = position(c);
    const Vec3f n = core::cross(pb - pa, pc - pb);
    if (!(dot(n, n) > 0)) return;  // degenerate: two crossings met at a corner
    if (dot(n, outward) < 0) std::swap(b, c);  // Ng = (P1-P0) x (P2-P1) points out of the blob
    vertices.insert(vertices.end(), {a, b, c});
  }

  const BlobbyField& field_;
  float cell_;
  std::unordered_map<uint64_t, int> vertexOfEdge_;
};

// The request's vertex and varying variables (one value a blob) blended at each mesh vertex
// by the blobs' fields there; constant ones as they are.
void blendVariables(const rib::Request& r, const BlobbyField& field, const rib::FloatArray& P, int colorComponents,
                    rib::Request& mesh) {
  using rib::StorageClass;
  const size_t leaves = size_t(std::max(r.arg<rib::BlobbyArgs>().nleaf(), 0));
  std::vector<float> weights;
  for (const rib::Parameter& v : r.params) {
    if (!v.declared || !v.floats() || v.name == "P" || v.name == "N") continue;
    const StorageClass storage = v.decl.storageClass;
    if (storage == StorageClass::Constant) {
      mesh.params.push_back(v);
      continue;
    }
    if (storage != StorageClass::Vertex && storage != StorageClass::Varying) continue;
    const size_t comps = size_t(v.decl.componentsPerElement(colorComponents));
    const rib::FloatArray& src = *v.floats();
    if (leaves == 0 || src.size() < leaves * comps) continue;
    rib::Parameter q = v;
    q.decl.storageClass = StorageClass::Vertex;
    q.token = rib::declarationText(q.decl) + " " + q.name;
    rib::FloatArray values;
    values.reserve(P.size() / 3 * comps);
    for (size_t i = 0; i + 2 < P.size(); i += 3) {
      field.leafValues({P[i], P[i + 1], P[i + 2]}, weights);
      float total = 0;
      for (size_t l = 0; l < std::min(leaves, weights.size()); ++l) total += weights[l];
      for (size_t c = 0; c < comps; ++c) {
        float x = 0;
        for (size_t l = 0; l < std::min(leaves, weights.size()); ++l) x += weights[l] * src[l * comps + c];
        values.push_back(total > 0 ? x / total : src[c]);
      }
    }
    q.value = std::move(values);
    mesh.params.push_back(std::move(q));
  }
}

}  // namespace

std::unique_ptr<Shape> makeBlobby(const rib::Request& request, const state::Attributes& attributes,
                                  const rib::DiagnosticSink& sink, const Tessellation& tessellation) {
  std::string error;
  std::optional<BlobbyField> field = BlobbyField::parse(request, error);
  if (!field) {
    rib::report(sink, request, rib::ErrorCode::Range, rib::Severity::Error, error + "; not rendered");
    return nullptr;
  }
  if (field->hasRepellingPlanes())
    field->readGrounds(tessellation.objectToWorld(), [&](const std::string& name, const std::string& why) {
      rib::report(sink, request, rib::ErrorCode::NoFile, rib::Severity::Warning,
                  "repelling plane's depth map \"" + name + "\" " + why + "; that plane repels nothing");
    });
  Vec3f lower, upper;
  if (!field->bounds(lower, upper)) return nullptr;  // no blob with a field: nothing to see
  const Vec3f extent = upper - lower;
  const float longest = std::max({extent.x, extent.y, extent.z});
  if (!(longest > 0) || !std::isfinite(longest) || !finite(lower) || !finite(upper)) return nullptr;

  std::vector<Vec3f> corners;
  for (int k = 0; k < 8; ++k) corners.push_back({k & 1 ? upper.x : lower.x, k & 2 ? upper.y : lower.y, k & 4 ? upper.z : lower.z});
  // Tessellation's segments span 4 pixels; a cube spans 2 at ShadingRate 1, and the side of
  // a shading sample's area at others.
  const float rate = std::isfinite(attributes.shadingRate) ? std::clamp(attributes.shadingRate, 0.25f, 64.f) : 1.f;
  int cubes = std::min(int(float(2 * tessellation.segments(corners, 1)) / std::sqrt(rate)), kMaxCubes);
  const double programLength = double(request.arg<rib::BlobbyArgs>().code().size());
  cubes = std::max(kMinCubes, std::min(cubes, int(std::cbrt(kMaxEvaluations / std::max(programLength, 1.0))) - 1));
  const float cell = longest / float(cubes);
  if (!(cell > 0) || !std::isfinite(cell)) return nullptr;
  // One cube of margin all round, where every blob's field has fallen to nothing.
  const Vec3f origin = lower - Vec3f{cell, cell, cell};
  auto count = [&](float e) { return std::clamp(int(std::ceil(e / cell)) + 2, 1, kMaxCubes + 2); };
  const int nx = count(extent.x), ny = count(extent.y), nz = count(extent.z);

  // The field at the grid's points, a slice of constant z at a time (two are kept).
  auto point = [&](int i, int j, int k) { return origin + Vec3f{float(i) * cell, float(j) * cell, float(k) * cell}; };
  const size_t sliceSize = size_t(nx + 1) * size_t(ny + 1);
  std::vector<float> below(sliceSize), above(sliceSize);
  auto fill = [&](std::vector<float>& slice, int k) {
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) slice[size_t(j) * size_t(nx + 1) + size_t(i)] = field->value(point(i, j, k));
  };
  IsoMesher mesher(*field, cell);
  fill(below, 0);
  for (int k = 0; k < nz; ++k) {
    fill(above, k + 1);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        std::array<Corner, 8> cube;
        bool anyIn = false, anyOut = false;
        for (int c = 0; c < 8; ++c) {
          const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
          const std::vector<float>& slice = dk ? above : below;
          const float f = slice[size_t(j + dj) * size_t(nx + 1) + size_t(i + di)];
          const size_t id = (size_t(k + dk) * size_t(ny + 1) + size_t(j + dj)) * size_t(nx + 1) + size_t(i + di);
          cube[size_t(c)] = {point(i + di, j + dj, k + dk), f, uint32_t(id)};
          (f > BlobbyField::kThreshold ? anyIn : anyOut) = true;
        }
        if (!anyIn || !anyOut) continue;
        for (const auto& t : kTetrahedra) mesher.tetrahedron({cube[size_t(t[0])], cube[size_t(t[1])], cube[size_t(t[2])], cube[size_t(t[3])]});
      }
    std::swap(below, above);
  }
  if (mesher.vertices.empty()) return nullptr;

  rib::Request mesh;
  mesh.id = rib::RequestId::PointsPolygons;
  mesh.where = request.where;
  rib::IntArray nverts(mesher.vertices.size() / 3, 3);
  mesh.args = {std::move(nverts), std::move(mesher.vertices)};
  blendVariables(request, *field, mesher.P, int(attributes.color.size()), mesh);
  mesh.params.push_back(floatVariable("P", "vertex point", std::move(mesher.P)));
  if (!request.param("N")) mesh.params.push_back(floatVariable("N", "vertex normal", std::move(mesher.N)));
  auto shape = std::make_unique<TessellatedSurface>(std::move(mesh), attributes, sink);
  if (!shape->valid()) return nullptr;
  return shape;
}

}  // namespace ribfarm::geometry
