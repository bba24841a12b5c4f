#include "renderer/geometry/DicedPolygons.h"

#include <array>
#include <cmath>
#include <map>

#include "renderer/geometry/DisplacementGrid.h"
#include "renderer/geometry/PatchNet.h"
#include "renderer/geometry/PolygonMesh.h"
#include "renderer/geometry/TessellatedSurface.h"

namespace ribfarm::geometry {
namespace {

using Barycentric = std::array<float, 3>;

// Points a polygon patch's side is measured through.
constexpr size_t kPolygonSideSamples = 9;

Barycentric corner(int k) {
  Barycentric b{};
  b[size_t(k)] = 1;
  return b;
}
Barycentric mid(Barycentric x, Barycentric y) { return {(x[0] + y[0]) / 2, (x[1] + y[1]) / 2, (x[2] + y[2]) / 2}; }

// One of a triangle's three quads: its triangle and its corners' barycentric coordinates.
struct TriangleQuad {
  uint32_t triangle;
  std::array<Barycentric, 4> corners;

  Barycentric at(float a, float b) const {
    Barycentric out;
    for (size_t k = 0; k < 3; ++k)
      out[k] = (1 - a) * (1 - b) * corners[0][k] + a * (1 - b) * corners[1][k] + a * b * corners[2][k] + (1 - a) * b * corners[3][k];
    return out;
  }
};

}  // namespace

std::optional<DicedSurface> dicePolygons(const rib::Request& request, const state::Attributes& attributes,
                                         const rib::DiagnosticSink& sink, const Tessellation& tessellation,
                                         float pixelsPerSegment) {
  const std::unique_ptr<Shape> shape = makePolygonMesh(request, attributes, sink);
  if (!shape) return std::nullopt;
  const auto& polygons = static_cast<const PolygonMesh&>(*shape);
  const size_t triangles = polygons.triangleCount();
  if (triangles == 0) return std::nullopt;

  // The net's points: the mesh's vertices, then its edges' midpoints, then the triangles' centres.
  // Vertices at the same position are one point (welded): faces of an unwelded mesh, each with
  // vertices of its own, then share their diced edges and move as one surface.
  uint32_t vertexPoints = 0;
  std::map<std::array<float, 3>, uint32_t> pointAt;
  std::vector<uint32_t> weldedVertex;
  for (size_t t = 0; t < triangles; ++t)
    for (uint32_t v : polygons.triangleVertices(unsigned(t))) vertexPoints = std::max(vertexPoints, v + 1);
  weldedVertex.resize(vertexPoints);
  for (uint32_t v = 0; v < vertexPoints; ++v) {
    const Vec3f p = polygons.objectPosition(v);
    weldedVertex[v] = pointAt.try_emplace({p.x, p.y, p.z}, v).first->second;
  }
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
  auto midpoint = [&](uint32_t x, uint32_t y) {
    return midpoints.try_emplace(std::minmax(x, y), vertexPoints + uint32_t(midpoints.size())).first->second;
  };
  std::vector<NetPatch> patches;
  std::vector<TriangleQuad> quads;
  for (size_t t = 0; t < triangles; ++t) {
    const std::array<uint32_t, 3> given = polygons.triangleVertices(unsigned(t));
    const std::array<uint32_t, 3> v{weldedVertex[given[0]], weldedVertex[given[1]], weldedVertex[given[2]]};
    const Vec3f p0 = polygons.objectPosition(v[0]), p1 = polygons.objectPosition(v[1]), p2 = polygons.objectPosition(v[2]);
    // The quads wind like the face, which decides the diced mesh's outward side.
    const bool reversed = dot(cross(p1 - p0, p2 - p0), polygons.faceNormal(polygons.triangleFace(unsigned(t)))) < 0;
    const std::array<int, 3> order = reversed ? std::array{0, 2, 1} : std::array{0, 1, 2};
    for (int k = 0; k < 3; ++k) {
      const int here = order[size_t(k)], next = order[size_t((k + 1) % 3)], before = order[size_t((k + 2) % 3)];
      patches.push_back({v[size_t(here)], midpoint(v[size_t(here)], v[size_t(next)]), 0, midpoint(v[size_t(before)], v[size_t(here)])});
      quads.push_back({uint32_t(t), {corner(here), mid(corner(here), corner(next)), Barycentric{1.f / 3, 1.f / 3, 1.f / 3},
                                     mid(corner(before), corner(here))}});
    }
  }
  const uint32_t centreBase = vertexPoints + uint32_t(midpoints.size());
  for (size_t p = 0; p < patches.size(); ++p) patches[p][2] = centreBase + uint32_t(p / 3);

  auto position = [&](const DicedNet::Site& site, Barycentric* weights = nullptr) {
    const TriangleQuad& q = quads[site.patch];
    const Barycentric b = q.at(site.a, site.b);
    if (weights) *weights = b;
    const std::array<uint32_t, 3> v = polygons.triangleVertices(q.triangle);
    return b[0] * polygons.objectPosition(v[0]) + b[1] * polygons.objectPosition(v[1]) + b[2] * polygons.objectPosition(v[2]);
  };
  auto sidePixels = [&](size_t p, int side) {
    return patchSidePixels<kPolygonSideSamples>(tessellation, kSegmentsWithoutCamera * pixelsPerSegment, p, side,
                                         [&](const DicedNet::Site& site) { return position(site); });
  };
  const DicedNet net = diceNet(patches, sidePixels, pixelsPerSegment, Tessellation::kMaxDicedSide, kMaxDicedVertices, tessellation);

  DicedSurface out;
  const size_t n = net.vertices.size();
  rib::FloatArray P(3 * n);
  out.resizeVertices(n);
  for (size_t i = 0; i < n; ++i) {
    const DicedNet::Site& site = net.vertices[i];
    Barycentric b;
    const Vec3f p = position(site, &b);
    P[3 * i] = p.x;
    P[3 * i + 1] = p.y;
    P[3 * i + 2] = p.z;
    const std::array<uint32_t, 3> v = polygons.triangleVertices(quads[site.patch].triangle);
    out.u[i] = b[1];
    out.v[i] = b[2];
    out.dPdu[i] = polygons.objectPosition(v[1]) - polygons.objectPosition(v[0]);
    out.dPdv[i] = polygons.objectPosition(v[2]) - polygons.objectPosition(v[0]);
    out.du[i] = out.dv[i] = 0.5f / float(net.patchSegments[site.patch]);
  }

  out.mesh = netMesh(net, request.where);
  rib::Request& mesh = out.mesh;
  meshNormals(mesh, P, out.N);
  mesh.params.push_back(floatVariable("P", "vertex point", std::move(P)));

  // A vertex's facevarying values: those of a corner in the patch that made it.
  out.cornerOfVertex.assign(n, UINT32_MAX);
  for (size_t c = 0; c < net.corners.size(); ++c) {
    const uint32_t v = net.triangles[c / 3][c % 3];
    if (net.corners[c].patch == net.vertices[v].patch && out.cornerOfVertex[v] == UINT32_MAX) out.cornerOfVertex[v] = uint32_t(c);
  }
  for (size_t c = 0; c < net.corners.size(); ++c) {
    uint32_t& k = out.cornerOfVertex[net.triangles[c / 3][c % 3]];
    if (k == UINT32_MAX) k = uint32_t(c);
  }
  for (uint32_t& k : out.cornerOfVertex)
    if (k == UINT32_MAX) k = 0;  // a vertex no triangle kept: nothing reads it

  bool textureCoordinates = false;
  std::vector<size_t> varying;  // the variables faces may disagree on, by index into mesh.params
  for (const MeshVariable& var : polygons.allVariables()) {
    const std::string& name = var.param->name;
    textureCoordinates |= name == "st" || name == "s" || name == "t";
    if (var.storageClass == rib::StorageClass::Constant) {
      mesh.params.push_back(*var.param);
      continue;
    }
    rib::FloatArray values;
    values.reserve(net.corners.size() * size_t(var.components));
    for (const DicedNet::Site& site : net.corners) {
      const Barycentric b = quads[site.patch].at(site.a, site.b);
      for (int k = 0; k < var.components; ++k)
        values.push_back(polygons.interpolate(var, quads[site.patch].triangle, k, b[0], b[1], b[2]));
    }
    if (name == "N" || name == "Np") {
      // The shader's normal (the diced mesh's own comes from its faces): where faces meet, the
      // sum of theirs, so that points welded from several vertices move along one normal.
      std::vector<Vec3f> sum(n);
      for (size_t c = 0; c < net.corners.size(); ++c)
        sum[net.triangles[c / 3][c % 3]] += Vec3f{values[3 * c], values[3 * c + 1], values[3 * c + 2]};
      for (size_t i = 0; i < n; ++i) {
        const Vec3f unit = normalize(sum[i]);
        if (std::isfinite(unit.x + unit.y + unit.z) && dot(unit, unit) > 0) out.N[i] = unit;
      }
      continue;
    }
    varying.push_back(mesh.params.size());
    rib::Parameter p = *var.param;
    p.decl.storageClass = rib::StorageClass::FaceVarying;
    if (p.decl.type == rib::ValueType::Integer) p.decl.type = rib::ValueType::Float;
    p.token = rib::declarationText(p.decl) + " " + p.name;
    p.value = std::move(values);
    mesh.params.push_back(std::move(p));
  }
  if (!textureCoordinates) {
    rib::FloatArray st;
    st.reserve(2 * net.corners.size());
    for (const DicedNet::Site& site : net.corners) {
      const Barycentric b = quads[site.patch].at(site.a, site.b);
      st.insert(st.end(), {b[1], b[2]});
    }
    mesh.params.push_back(floatVariable("st", "facevarying float[2]", std::move(st)));
  }
  std::vector<const rib::FloatArray*> compared;
  for (size_t k : varying) compared.push_back(mesh.params[k].floats());
  out.seamCorners = seamCorners(net, out.cornerOfVertex, compared,
                                [&](size_t c) { return polygons.triangleFace(quads[net.corners[c].patch].triangle); });
  return out;
}

}  // namespace ribfarm::geometry
