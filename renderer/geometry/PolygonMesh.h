#pragma once
// Polygon, GeneralPolygon, PointsPolygons and PointsGeneralPolygons (RISpec 3.2 section
// 5.2) as one representation: faces made of loops of corners, each corner naming a vertex,
// plus the primitive's variables by storage class. Faces are triangulated once in object
// space; attach() moves the vertices to scene space and hands Embree the shape's own
// buffers, so the only per-triangle data are Embree's vertex indices, the face number, and
// the face-corner numbers where a facevarying variable needs them.
//
// u and v: RISpec leaves them to the implementation for polygons. When the primitive gives
// both texture coordinates ("st", or "s" and "t"), u = s and v = t, with dPdu and dPdv
// the derivatives along them over the hit triangle; otherwise u and v are the hit's
// barycentric coordinates in its triangle (P = P0 + u (P1-P0) + v (P2-P0)).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/geometry/Shape.h"

namespace ribfarm::geometry {

using core::Vec3f;

// The four requests reduced to faces of loops: face f has loops [faceLoops[f],
// faceLoops[f+1]), loop l has corners [loopCorners[l], loopCorners[l+1]), and corner c uses
// vertex cornerVertex[c]. Corners are numbered in the order the request lists them, which
// is the order of facevarying values.
struct PolygonFaces {
  std::vector<uint32_t> faceLoops{0};
  std::vector<uint32_t> loopCorners{0};
  std::vector<uint32_t> cornerVertex;

  size_t faceCount() const { return faceLoops.size() - 1; }
};

// A variable of the primitive, read in place from its request.
struct MeshVariable {
  const rib::Parameter* param = nullptr;
  rib::StorageClass storageClass = rib::StorageClass::Constant;
  int components = 0;

  float value(size_t element, int component) const {
    size_t k = element * size_t(components) + size_t(component);
    if (const rib::FloatArray* f = param->floats()) return (*f)[k];
    return float((*param->ints())[k]);
  }
};

class PolygonMesh final : public Shape {
 public:
  // The variables and `positions` ("P", 3 floats a vertex, or "Pw", 4 divided by w) are read
  // in place, so their request must outlive the shape; all are validated against the faces.
  PolygonMesh(const state::Attributes& attributes, const PolygonFaces& faces,
              const rib::Parameter& positions, size_t vertexCount, std::vector<MeshVariable> variables);

  // Builds in scene space. Embree reads the shape's buffers, so attach a shape once and keep
  // it alive while its scene is in use.
  unsigned attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) override;
  bool canDeform() const override { return true; }
  bool sameTopology(const Shape& other) const override;
  unsigned attachDeforming(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                           std::span<const Shape* const> samples, const MotionSteps& steps) override;
  void surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds needs) const override;
  SurfaceNeeds sameEverywhere() const override {
    return (Cs_ || Os_ ? 0 : kNeedsColors) | (variables_.empty() ? kNeedsVariables : 0);
  }

  size_t triangleCount() const { return triangleFaces_.size(); }
  // Before attach (DicedPolygons reads the mesh as it was given): the face each triangle came
  // from, in object space, the faces' normals, the positions and every variable but "P" and "Pw".
  uint32_t triangleFace(unsigned prim) const { return triangleFaces_[prim]; }
  Vec3f faceNormal(uint32_t face) const { return faceNormals_[face]; }
  Vec3f objectPosition(size_t vertex) const;
  std::vector<MeshVariable> allVariables() const;
  float interpolate(const MeshVariable& var, unsigned prim, int c, float b0, float b1, float b2) const;
  // Embree's vertex indices of a triangle (after attach: degenerate ones are gone).
  std::array<uint32_t, 3> triangleVertices(unsigned prim) const {
    const uint32_t* v = &indices_[3 * size_t(prim)];
    return {v[0], v[1], v[2]};
  }
  // A filter Embree runs on every candidate hit (intersection and occlusion rays), with
  // `userData` as its geometry user pointer; set before attach.
  void setHitFilter(RTCFilterFunctionN filter, void* userData) {
    filter_ = filter;
    filterData_ = userData;
  }
  // Bytes the shape holds (Embree's acceleration structure not included).
  size_t memoryBytes() const;

 private:
  // Moves the vertices to scene space and drops degenerate triangles; false when none is left.
  bool prepare(const state::Matrix4& toScene);
  unsigned commit(RTCDevice device, RTCScene scene);
  // The values of `var` at the triangle's three corners, component `c`.
  std::array<float, 3> cornerValues(const MeshVariable& var, unsigned prim, int c) const;
  Vec3f interpolateColor(const MeshVariable& var, unsigned prim, float b0, float b1, float b2) const;
  void parameters(unsigned prim, float b0, float b1, float b2, Vec3f e1, Vec3f e2, const HitRecord& hit,
                  SurfaceHit& out) const;

  const rib::Parameter& positions_;
  size_t vertexCount_;
  std::vector<uint32_t> triangleFaces_;  // the face each triangle came from
  // Each triangle's three face-corner numbers, in the order of Embree's vertices (barycentric
  // u weights corner 1, v corner 2); empty unless a variable is facevarying or facevertex.
  std::vector<std::array<uint32_t, 3>> triangleCorners_;
  std::vector<uint32_t> indices_;   // three vertex indices a triangle: Embree's index buffer
  std::vector<Vec3f> vertices_;     // scene space, plus one padding element Embree reads into
  std::vector<std::vector<Vec3f>> motionVertices_;  // per Embree time step when deforming
  RTCFilterFunctionN filter_ = nullptr;
  void* filterData_ = nullptr;
  std::vector<Vec3f> faceNormals_;  // object space until attach, then scene space and unit
  std::vector<MeshVariable> variables_;  // the user variables
  std::optional<MeshVariable> N_, Cs_, Os_, s_, t_, st_;  // "N" or "Np", and the others RISpec names
  Vec3f color_, opacity_;
  state::Matrix4 toObject_;  // for carrying "N" to scene space (inverse transpose)
};

}  // namespace ribfarm::geometry
