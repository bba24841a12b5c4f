#pragma once
// A primitive diced for displacement: a PointsPolygons mesh in object space whose "P" the
// displacement shader moves, and what the shader sees at each of its vertices (the surface's
// normal, parameters and derivatives before it moves). The mesh's other variables are vertex
// values, or facevarying ones (a polygon mesh's: faces that share a vertex may disagree, as at
// texture seams), a vertex's then read at the corner cornerOfVertex names. A trimmed
// NuPatch's grid keeps its trim region, applied to the moved grid's hits.
#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/core/Vector.h"
#include "renderer/geometry/PatchNet.h"
#include "renderer/geometry/TrimRegion.h"
#include "renderer/rib/Request.h"

namespace ribfarm::geometry {

struct DicedSurface {
  rib::Request mesh;               // "vertex point P" and the primitive's variables
  std::vector<core::Vec3f> N;      // object space, RISpec's outward normal, unit
  std::vector<core::Vec3f> dPdu, dPdv;  // object space
  std::vector<float> u, v, du, dv;
  std::vector<uint32_t> cornerOfVertex;  // empty when no variable is facevarying
  struct Trim {
    TrimRegion region;
    GridParameters grid;
  };
  std::optional<Trim> trim;

  size_t vertexCount() const { return N.size(); }
  // The element of `p` (a variable of `mesh`) that holds vertex `vertex`'s value.
  size_t element(const rib::Parameter& p, size_t vertex) const {
    return p.decl.storageClass == rib::StorageClass::FaceVarying && !cornerOfVertex.empty() ? cornerOfVertex[vertex] : vertex;
  }
};

// The mesh of a diced net: its triangles as a PointsPolygons request from `where`, no variables yet.
rib::Request netMesh(const DicedNet& net, const rib::SourceLocation& where);

// Area-weighted normals of the faces around each vertex of a PointsPolygons mesh with
// positions `P` (3 floats a vertex), in the faces' winding; where they cancel, N keeps its value.
void meshNormals(const rib::Request& mesh, const std::vector<float>& P, std::vector<core::Vec3f>& N);

}  // namespace ribfarm::geometry
