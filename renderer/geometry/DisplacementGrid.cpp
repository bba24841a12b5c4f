#include "renderer/geometry/DisplacementGrid.h"

#include <algorithm>
#include <cmath>

#include "renderer/geometry/DicedPolygons.h"
#include "renderer/geometry/DicedSubdivision.h"
#include "renderer/geometry/QuadricSurface.h"
#include "renderer/geometry/QuadricVariables.h"
#include "renderer/geometry/Shape.h"
#include "renderer/geometry/TessellatedSurface.h"

namespace ribfarm::geometry {
namespace {

// Segments along u and v for a quadric: the longest raster length of its u and v lines over
// a coarse net of samples, cut into pieces of `pixels`; as fine as allowed where the surface
// reaches behind the eye.
std::pair<int, int> quadricSides(const QuadricSurface& surface, const Tessellation& tessellation, float pixels) {
  constexpr int kNet = 9;
  constexpr int kWithoutCamera = 64;
  if (!tessellation.hasCamera()) return {kWithoutCamera, kWithoutCamera};
  Vec3f net[kNet][kNet];
  for (int j = 0; j < kNet; ++j)
    for (int i = 0; i < kNet; ++i) {
      auto r = tessellation.raster(toFloat(surface.frame(double(i) / (kNet - 1), double(j) / (kNet - 1)).P));
      if (!r) return {Tessellation::kMaxDicedSide, Tessellation::kMaxDicedSide};
      net[j][i] = *r;
    }
  auto rasterLength = [](Vec3f a, Vec3f b) { return std::hypot(b.x - a.x, b.y - a.y); };
  float alongU = 0, alongV = 0;
  for (int j = 0; j < kNet; ++j) {
    float lu = 0, lv = 0;
    for (int i = 0; i + 1 < kNet; ++i) {
      lu += rasterLength(net[j][i], net[j][i + 1]);
      lv += rasterLength(net[i][j], net[i + 1][j]);
    }
    alongU = std::fmax(alongU, lu);
    alongV = std::fmax(alongV, lv);
  }
  auto side = [&](float length) {
    const float n = std::isfinite(length) ? std::ceil(length / pixels) : float(Tessellation::kMaxDicedSide);
    return int(std::clamp(n, float(Tessellation::kMinSegments), float(Tessellation::kMaxDicedSide)));
  };
  return {side(alongU), side(alongV)};
}

std::optional<rib::Request> diceQuadric(const rib::Request& r, const state::Attributes& a, const rib::DiagnosticSink& sink,
                                        const Tessellation& tessellation) {
  std::unique_ptr<QuadricSurface> surface = makeQuadricSurface(r);
  if (!surface || surface->degenerate()) return std::nullopt;
  auto [segU, segV] = quadricSides(*surface, tessellation, std::sqrt(std::fmax(a.shadingRate, 1e-4f)));
  // At most kMaxDicedVertices: both sides shrunk alike.
  const double over = double(segU + 1) * double(segV + 1) / double(kMaxDicedVertices);
  if (over > 1) {
    segU = std::max(Tessellation::kMinSegments, int(double(segU) / std::sqrt(over)));
    segV = std::max(Tessellation::kMinSegments, int(double(segV) / std::sqrt(over)));
  }
  segU = std::max(1, tessellation.chosen(segU));
  segV = std::max(1, tessellation.chosen(segV));
  const int gridU = segU + 1, gridV = segV + 1;
  const std::vector<QuadricVariable> variables = readQuadricVariables(r, int(a.color.size()), sink);
  rib::FloatArray P, N, st;
  std::vector<rib::FloatArray> values(variables.size());
  bool reversed = false;  // whether dPdu x dPdv points against the outward normal
  for (int gv = 0; gv < gridV; ++gv) {
    const double v = double(gv) / segV;
    for (int gu = 0; gu < gridU; ++gu) {
      const double u = double(gu) / segU;
      const QuadricFrame f = surface->frame(u, v);
      if (gv == gridV / 2 && gu == gridU / 2) reversed = dot(cross(f.dPdu, f.dPdv), f.N) < 0;
      P.insert(P.end(), {float(f.P.x), float(f.P.y), float(f.P.z)});
      N.insert(N.end(), {float(f.N.x), float(f.N.y), float(f.N.z)});
      st.insert(st.end(), {float(u), float(v)});
      for (size_t k = 0; k < variables.size(); ++k) {
        float out[16] = {};
        const int comps = std::min(variables[k].components, 16);
        variables[k].evaluate(float(u), float(v), out);
        values[k].insert(values[k].end(), out, out + comps);
      }
    }
  }
  rib::Request mesh = gridMesh(gridU, gridV, r.where);
  if (reversed) {
    rib::IntArray& verts = std::get<rib::IntArray>(mesh.args[1]);
    for (size_t q = 0; q + 3 < verts.size(); q += 4) std::swap(verts[q + 1], verts[q + 3]);
  }
  mesh.params.push_back(floatVariable("P", "vertex point", std::move(P)));
  if (!r.param("N")) mesh.params.push_back(floatVariable("N", "vertex normal", std::move(N)));
  if (!r.param("st") && !r.param("s") && !r.param("t")) mesh.params.push_back(floatVariable("st", "vertex float[2]", std::move(st)));
  for (size_t k = 0; k < variables.size(); ++k) {
    const rib::Parameter* given = r.param(variables[k].name);
    if (!given || !given->declared) continue;
    rib::Parameter p = *given;
    p.decl.storageClass = rib::StorageClass::Vertex;
    p.token = rib::declarationText(p.decl) + " " + p.name;
    p.value = std::move(values[k]);
    mesh.params.push_back(std::move(p));
  }
  return mesh;
}

Vec3f at(const rib::FloatArray& values, size_t i) { return {values[3 * i], values[3 * i + 1], values[3 * i + 2]}; }

// The grid's vertices along u (the mesh is gridMesh's quads, u varying fastest).
size_t gridWidth(const rib::Request& mesh, size_t vertices) {
  const auto* verts = std::get_if<rib::IntArray>(&mesh.args[1]);
  if (!verts || verts->size() < 4) return 0;
  const int width = std::max((*verts)[1], (*verts)[3]) - (*verts)[0];
  return width >= 2 && vertices % size_t(width) == 0 ? size_t(width) : 0;
}

// A grid mesh as a diced surface: u and v over the grid, P's derivatives by central
// differences (one-sided at its edges), the normals its own "N" or its quads'.
std::optional<DicedSurface> gridSurface(rib::Request mesh) {
  const rib::Parameter* positions = mesh.param("P");
  const rib::FloatArray* P = positions ? positions->floats() : nullptr;
  const size_t vertices = P ? P->size() / 3 : 0;
  const size_t width = gridWidth(mesh, vertices);
  if (!P || width == 0) return std::nullopt;
  const size_t height = vertices / width;
  DicedSurface out;
  out.N.assign(vertices, Vec3f{});
  if (const rib::Parameter* given = mesh.param("N");
      given && given->floats() && given->floats()->size() == P->size() && given->decl.storageClass == rib::StorageClass::Vertex)
    for (size_t i = 0; i < vertices; ++i) out.N[i] = normalize(at(*given->floats(), i));
  else
    meshNormals(mesh, *P, out.N);
  const float du = 1.f / float(width - 1), dv = 1.f / float(height - 1);
  out.du.assign(vertices, du);
  out.dv.assign(vertices, dv);
  for (size_t i = 0; i < vertices; ++i) {
    const size_t gu = i % width, gv = i / width;
    out.u.push_back(float(gu) * du);
    out.v.push_back(float(gv) * dv);
    const size_t u0 = gu > 0 ? i - 1 : i, u1 = gu + 1 < width ? i + 1 : i;
    const size_t v0 = gv > 0 ? i - width : i, v1 = gv + 1 < height ? i + width : i;
    out.dPdu.push_back((at(*P, u1) - at(*P, u0)) / (float(u1 - u0) * du));
    out.dPdv.push_back((at(*P, v1) - at(*P, v0)) / (float((v1 - v0) / width) * dv));
  }
  std::erase_if(mesh.params, [](const rib::Parameter& p) { return p.name == "N"; });
  out.mesh = std::move(mesh);
  return out;
}

}  // namespace

bool dicedForDisplacement(const rib::Request& request) {
  using rib::PrimitiveFamily;
  const PrimitiveFamily f = rib::primitiveFamily(request.id);
  return f == PrimitiveFamily::Quadric || f == PrimitiveFamily::Patch || f == PrimitiveFamily::Polygon ||
         f == PrimitiveFamily::Subdivision || f == PrimitiveFamily::Blobby ||
         f == PrimitiveFamily::Nupatch;
}

std::optional<DicedSurface> diceForDisplacement(const rib::Request& request, const state::Attributes& attributes,
                                                const rib::DiagnosticSink& sink, const Tessellation& tessellation,
                                                RTCDevice device) {
  using rib::PrimitiveFamily;
  const float side = std::sqrt(std::fmax(attributes.shadingRate, 1e-4f));
  const Tessellation fine = tessellation.diced(side);
  std::unique_ptr<Shape> tessellated;
  switch (rib::primitiveFamily(request.id)) {
    case PrimitiveFamily::Quadric: {
      std::optional<rib::Request> grid = diceQuadric(request, attributes, sink, tessellation);
      return grid ? gridSurface(std::move(*grid)) : std::nullopt;
    }
    case PrimitiveFamily::Polygon: return dicePolygons(request, attributes, sink, tessellation, std::clamp(side, 0.25f, 64.f));
    case PrimitiveFamily::Subdivision:
      return diceSubdivision(request, attributes, sink, tessellation, std::clamp(side, 0.25f, 64.f), device);
    case PrimitiveFamily::Blobby: {  // its iso-surface mesh, diced as a polygon mesh
      const std::unique_ptr<Shape> blobby = makeBlobby(request, attributes, sink, tessellation);
      const auto* mesh = dynamic_cast<const TessellatedSurface*>(blobby.get());
      return mesh ? dicePolygons(mesh->request(), attributes, sink, tessellation, std::clamp(side, 0.25f, 64.f)) : std::nullopt;
    }
    case PrimitiveFamily::Patch: tessellated = makePatchMesh(request, attributes, sink, fine); break;
    case PrimitiveFamily::Nupatch: tessellated = makeNuPatch(request, attributes, sink, fine); break;
    default: return std::nullopt;
  }
  const auto* surface = dynamic_cast<const TessellatedSurface*>(tessellated.get());
  const auto* trimmed = dynamic_cast<const TrimmedSurface*>(tessellated.get());
  if (trimmed) surface = &trimmed->tessellated();
  if (!surface) return std::nullopt;
  std::optional<DicedSurface> grid = gridSurface(surface->request());
  if (grid && trimmed) grid->trim = DicedSurface::Trim{trimmed->region(), trimmed->grid()};
  return grid;
}

}  // namespace ribfarm::geometry
