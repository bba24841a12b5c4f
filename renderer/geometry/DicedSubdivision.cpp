#include "renderer/geometry/DicedSubdivision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "renderer/geometry/DisplacementGrid.h"
#include "renderer/geometry/PatchNet.h"
#include "renderer/geometry/SubdivisionSurface.h"
#include "renderer/geometry/TessellatedSurface.h"

namespace ribfarm::geometry {
namespace {

// Points a side of the limit surface is measured through.
constexpr size_t kLimitSideSamples = 5;

// A patch of a face: the face and the map from the patch's (a, b) to the face's parameters.
struct FacePatch {
  unsigned face;
  // (u, v) = origin + a * alongA + b * alongB
  float u0, v0, ua, va, ub, vb;
  std::pair<float, float> at(float a, float b) const { return {u0 + a * ua + b * ub, v0 + a * va + b * vb}; }
};

// The quarter of a quad at its corner k, in the quad's (u, v): from the corner, towards the
// next corner's midpoint, the centre and the previous corner's midpoint.
FacePatch quadQuarter(unsigned face, int k) {
  static constexpr std::array<std::array<float, 2>, 4> kCorner{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const auto& c = kCorner[size_t(k)];
  const auto& next = kCorner[size_t((k + 1) % 4)];
  const auto& before = kCorner[size_t((k + 3) % 4)];
  return {face, c[0], c[1], (next[0] - c[0]) / 2, (next[1] - c[1]) / 2, (before[0] - c[0]) / 2, (before[1] - c[1]) / 2};
}

}  // namespace

std::optional<DicedSurface> diceSubdivision(const rib::Request& request, const state::Attributes& attributes,
                                            const rib::DiagnosticSink& sink, const Tessellation& tessellation,
                                            float pixelsPerSegment, RTCDevice device) {
  std::unique_ptr<Shape> shape = makeSubdivisionMesh(request, attributes, sink, nullptr);
  if (!shape || !device) return std::nullopt;
  auto& surface = static_cast<SubdivisionSurface&>(*shape);
  {
    RTCScene scratch = rtcNewScene(device);  // the limit surface, in object space
    const unsigned id = surface.attach(device, scratch, state::Matrix4());
    if (id != RTC_INVALID_GEOMETRY_ID) rtcCommitScene(scratch);  // completes the mesh's topology for rtcInterpolate
    rtcReleaseScene(scratch);
    if (id == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  }
  const SubdivisionSurface::Topology& topology = surface.topology();
  const uint32_t vertexPoints = uint32_t(surface.vertexCount());

  // Faces Embree draws: not holes, and without "interpolateboundary" none with a vertex on
  // the boundary (an edge of one face).
  std::vector<size_t> firstCorner(topology.faces.size() + 1, 0);
  for (size_t f = 0; f < topology.faces.size(); ++f) firstCorner[f + 1] = firstCorner[f] + topology.faces[f];
  if (firstCorner.back() > topology.indices.size()) return std::nullopt;
  auto vertex = [&](size_t f, size_t k) { return topology.indices[firstCorner[f] + k % topology.faces[f]]; };
  std::vector<bool> onBoundary(vertexPoints, false);
  if (!topology.interpolateBoundary) {
    std::map<std::pair<uint32_t, uint32_t>, int> edgeFaces;
    for (size_t f = 0; f < topology.faces.size(); ++f)
      for (size_t k = 0; k < topology.faces[f]; ++k) ++edgeFaces[std::minmax(vertex(f, k), vertex(f, k + 1))];
    for (const auto& [edge, faces] : edgeFaces)
      if (faces == 1)
        for (uint32_t v : {edge.first, edge.second})
          if (v < vertexPoints) onBoundary[v] = true;
  }
  std::vector<bool> hole(topology.faces.size(), false);
  for (unsigned h : topology.holes)
    if (h < hole.size()) hole[h] = true;
  bool allQuads = true;
  for (unsigned n : topology.faces) allQuads &= n == 4;

  // The net's points: the mesh's vertices, then edge midpoints, then face centres.
  std::vector<NetPatch> patches;
  std::vector<FacePatch> facePatches;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
  auto midpoint = [&](uint32_t x, uint32_t y) {
    return midpoints.try_emplace(std::minmax(x, y), vertexPoints + uint32_t(midpoints.size())).first->second;
  };
  const uint32_t centres = vertexPoints + uint32_t(topology.indices.size());
  for (size_t f = 0; f < topology.faces.size(); ++f) {
    const size_t n = topology.faces[f];
    bool drawn = !hole[f] && n >= 3;
    for (size_t k = 0; drawn && k < n; ++k) drawn = vertex(f, k) < vertexPoints && !onBoundary[vertex(f, k)];
    if (!drawn) continue;
    if (allQuads) {
      patches.push_back({vertex(f, 0), vertex(f, 1), vertex(f, 2), vertex(f, 3)});
      facePatches.push_back({unsigned(f), 0, 0, 1, 0, 0, 1});
      continue;
    }
    for (size_t k = 0; k < n; ++k) {
      const uint32_t here = vertex(f, k), next = vertex(f, k + 1), before = vertex(f, k + n - 1);
      patches.push_back({here, midpoint(here, next), centres + uint32_t(f), midpoint(before, here)});
      facePatches.push_back(n == 4 ? quadQuarter(unsigned(f), int(k))
                                   : FacePatch{unsigned(f), 2.f * float(k % 4) + 0.5f, 2.f * float(k / 4) + 0.5f, 1, 0, 0, 1});
    }
  }
  if (patches.empty()) return std::nullopt;

  struct Limit {
    Vec3f P, dPdu, dPdv;
    float u, v;
  };
  auto limit = [&](const DicedNet::Site& site) {
    const FacePatch& fp = facePatches[site.patch];
    Limit l;
    std::tie(l.u, l.v) = fp.at(site.a, site.b);
    surface.limit(fp.face, l.u, l.v, l.P, l.dPdu, l.dPdv);
    return l;
  };
  // Sides measured through samples along the limit surface (its edges curve).
  auto sidePixels = [&](size_t p, int side) {
    return patchSidePixels<kLimitSideSamples>(tessellation, kSegmentsWithoutCamera * pixelsPerSegment, p, side,
                                         [&](const DicedNet::Site& site) { return limit(site).P; });
  };
  const DicedNet net = diceNet(patches, sidePixels, pixelsPerSegment, Tessellation::kMaxDicedSide, kMaxDicedVertices, tessellation);

  DicedSurface out;
  const size_t n = net.vertices.size();
  rib::FloatArray P(3 * n), Cs;
  out.resizeVertices(n);
  std::vector<Vec3f> limitNormals(n);
  for (size_t i = 0; i < n; ++i) {
    const DicedNet::Site& site = net.vertices[i];
    const Limit l = limit(site);
    P[3 * i] = l.P.x;
    P[3 * i + 1] = l.P.y;
    P[3 * i + 2] = l.P.z;
    out.u[i] = l.u;
    out.v[i] = l.v;
    out.dPdu[i] = l.dPdu;
    out.dPdv[i] = l.dPdv;
    out.du[i] = out.dv[i] = (allQuads ? 1.f : 0.5f) / float(net.patchSegments[site.patch]);
    limitNormals[i] = cross(l.dPdu, l.dPdv);
    if (surface.hasColors()) {
      const Vec3f c = surface.limitColor(facePatches[site.patch].face, l.u, l.v);
      Cs.insert(Cs.end(), {c.x, c.y, c.z});
    }
  }
  out.mesh = netMesh(net, request.where);
  rib::Request& mesh = out.mesh;
  // The limit normal, or the diced faces' where the derivatives vanish (extraordinary points).
  meshNormals(mesh, P, out.N);
  for (size_t i = 0; i < n; ++i) {
    const float l = length(limitNormals[i]);
    if (l > 0 && std::isfinite(l)) out.N[i] = limitNormals[i] / l;
  }
  mesh.params.push_back(floatVariable("P", "vertex point", std::move(P)));
  if (!Cs.empty()) mesh.params.push_back(floatVariable("Cs", "vertex color", std::move(Cs)));
  // The face parameters as texture coordinates, facevarying: faces meeting at a vertex differ.
  rib::FloatArray st;
  st.reserve(2 * net.corners.size());
  for (const DicedNet::Site& site : net.corners) {
    auto [u, v] = facePatches[site.patch].at(site.a, site.b);
    st.insert(st.end(), {u, v});
  }
  mesh.params.push_back(floatVariable("st", "facevarying float[2]", std::move(st)));
  out.cornerOfVertex.assign(n, 0);
  std::vector<bool> set(n, false);
  for (size_t c = 0; c < net.corners.size(); ++c) {
    const uint32_t v = net.triangles[c / 3][c % 3];
    if (!set[v] && net.corners[c].patch == net.vertices[v].patch) {
      out.cornerOfVertex[v] = uint32_t(c);
      set[v] = true;
    }
  }
  return out;
}

}  // namespace ribfarm::geometry
