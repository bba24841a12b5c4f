#pragma once
// A primitive diced for displacement: a PointsPolygons mesh in object space whose "P" the
// displacement shader moves, and what the shader sees at each of its vertices (the surface's
// normal, parameters and derivatives before it moves). The mesh's other variables are vertex
// values, or facevarying ones (a polygon mesh's: faces that share a vertex may disagree, as at
// texture seams), a vertex's then read at the corner cornerOfVertex names. Where the faces
// meeting at a vertex disagree, seamCorners names a corner of each further face: the vertex is
// displaced with each face's values and moved to the average, so the surface stays closed and
// each face's values count (where they displace alike, the average is what each gives). A
// trimmed NuPatch's grid keeps its trim region, applied to the moved grid's hits.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "renderer/core/Vector.h"
#include "renderer/geometry/PatchNet.h"
#include "renderer/geometry/Tessellation.h"
#include "renderer/geometry/TrimRegion.h"
#include "renderer/rib/Request.h"

namespace ribfarm::geometry {

struct DicedSurface {
  rib::Request mesh;               // "vertex point P" and the primitive's variables
  std::vector<core::Vec3f> N;      // object space, RISpec's outward normal, unit
  std::vector<core::Vec3f> dPdu, dPdv;  // object space
  std::vector<float> u, v, du, dv;
  std::vector<uint32_t> cornerOfVertex;  // empty when no variable is facevarying
  struct SeamCorner {
    uint32_t vertex, corner;
  };
  std::vector<SeamCorner> seamCorners;  // by vertex, then corner
  struct Trim {
    TrimRegion region;
    GridParameters grid;
  };
  std::optional<Trim> trim;

  size_t vertexCount() const { return N.size(); }
  // Room for n vertices' shading values, N zero until set.
  void resizeVertices(size_t n) {
    N.assign(n, core::Vec3f{});
    for (auto* d : {&dPdu, &dPdv}) d->resize(n);
    for (auto* f : {&u, &v, &du, &dv}) f->resize(n);
  }
  // The element of `p` (a variable of `mesh`) that holds vertex `vertex`'s value.
  size_t element(const rib::Parameter& p, size_t vertex) const {
    return p.decl.storageClass == rib::StorageClass::FaceVarying && !cornerOfVertex.empty() ? cornerOfVertex[vertex] : vertex;
  }
  // The same at a seam corner.
  static size_t element(const rib::Parameter& p, const SeamCorner& seam) {
    return p.decl.storageClass == rib::StorageClass::FaceVarying ? seam.corner : seam.vertex;
  }
};

// The seam corners of a diced net: at each vertex, a corner of each further face (`faceOf` a
// net corner's face; a face's values are continuous within it) whose `values` (facevarying
// variables, one element a net corner) differ from those of the corners already chosen, the
// first being cornerOfVertex's. Values agree within a relative 1e-5 (one face's rounding).
std::vector<DicedSurface::SeamCorner> seamCorners(const DicedNet& net, std::span<const uint32_t> cornerOfVertex,
                                                  std::span<const rib::FloatArray* const> values,
                                                  const std::function<uint32_t(size_t corner)>& faceOf);

// The mesh of a diced net: its triangles as a PointsPolygons request from `where`, no variables yet.
rib::Request netMesh(const DicedNet& net, const rib::SourceLocation& where);

// Segments a patch side gets without a camera.
inline constexpr int kSegmentsWithoutCamera = 8;

// The length on screen of side `side` of net patch `patch` (0..3: b = 0, a = 1, b = 1, a = 0),
// measured through `Samples` points along it at `position(site)`, so that a side crossing the
// eye's plane counts its part in front (one behind the eye altogether gets one segment); with
// no camera, `withoutCamera` pixels.
template <size_t Samples, typename Position>
float patchSidePixels(const Tessellation& tessellation, float withoutCamera, size_t patch, int side, Position&& position) {
  if (!tessellation.hasCamera()) return withoutCamera;
  static constexpr std::array<std::array<float, 4>, 4> kEnds{{{0, 0, 1, 0}, {1, 0, 1, 1}, {0, 1, 1, 1}, {0, 0, 0, 1}}};
  const auto& e = kEnds[size_t(side)];
  std::array<Vec3f, Samples> along;
  for (size_t k = 0; k < Samples; ++k) {
    const float t = float(k) / float(Samples - 1);
    along[k] = position(DicedNet::Site{uint32_t(patch), e[0] + t * (e[2] - e[0]), e[1] + t * (e[3] - e[1])});
  }
  return tessellation.rasterLength(along);
}

// Area-weighted normals of the faces around each vertex of a PointsPolygons mesh with
// positions `P` (3 floats a vertex), in the faces' winding; where they cancel, N keeps its value.
void meshNormals(const rib::Request& mesh, const std::vector<float>& P, std::vector<core::Vec3f>& N);

}  // namespace ribfarm::geometry
