#pragma once
// SubdivisionMesh (RISpec 3.2 5.5): Catmull-Clark limit surfaces on Embree's subdivision
// geometry, with the "crease", "corner", "hole" and "interpolateboundary" tags. Under
// deformation motion blur the control vertices move between time steps.
#include <vector>

#include "renderer/geometry/Shape.h"

namespace ribfarm::geometry {

using core::Vec3f;

class SubdivisionSurface final : public Shape {
 public:
  struct Topology {
    std::vector<unsigned> faces, indices;  // vertices per face, vertex per corner
    std::vector<unsigned> creaseEdges;     // pairs of vertices
    std::vector<float> creaseWeights;
    std::vector<unsigned> cornerVertices;
    std::vector<float> cornerWeights;
    std::vector<unsigned> holes;
    bool interpolateBoundary = false;
  };
  // edgeLevels: segments for each face's edges, in the order of topology.indices (the edge from
  // each corner to the next); empty for Embree's default.
  SubdivisionSurface(Topology topology, std::vector<Vec3f> positions, std::vector<Vec3f> vertexColors,
                     std::vector<float> edgeLevels = {});
  ~SubdivisionSurface() override;
  SubdivisionSurface(const SubdivisionSurface&) = delete;
  SubdivisionSurface& operator=(const SubdivisionSurface&) = delete;

  unsigned attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) override;
  bool canDeform() const override { return true; }
  bool sameTopology(const Shape& other) const override;
  unsigned attachDeforming(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                           std::span<const Shape* const> samples, const MotionSteps& steps) override;
  void surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds needs) const override;

  const Topology& topology() const { return topology_; }
  size_t vertexCount() const { return positions_.size(); }
  bool hasColors() const { return !vertexColors_.empty(); }
  // After attach: the limit surface at (u, v) of `face` (Embree's parameters: a quad's own,
  // other faces' N quads at U = 2 (i % 4) + 0.5 + a, V = 2 (i / 4) + 0.5 + b), in the space
  // it was attached in, at its motion time step `timeStep`, and its "Cs" there.
  void limit(unsigned face, float u, float v, Vec3f& P, Vec3f& dPdu, Vec3f& dPdv, unsigned timeStep = 0) const;
  Vec3f limitColor(unsigned face, float u, float v) const;

 private:
  // Attaches the mesh at each time step: the blend of `samples` (this mesh first) `steps` give.
  unsigned attachSteps(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                       std::span<const SubdivisionSurface* const> samples, const MotionSteps& steps);

  Topology topology_;
  std::vector<Vec3f> positions_;      // object space
  std::vector<Vec3f> vertexColors_;   // "Cs" per vertex, or empty
  std::vector<float> edgeLevels_;     // per face corner, or empty
  RTCGeometry geometry_ = nullptr;    // kept for rtcInterpolate at hits
  unsigned timeSteps_ = 1;
};

}  // namespace ribfarm::geometry
