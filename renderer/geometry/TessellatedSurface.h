#pragma once
// A curved surface turned into a polygon mesh: a PointsPolygons request over a grid of
// evaluated points, owned here because the mesh reads its variables in place. Its face lists
// are let go once the mesh is attached: the mesh holds its triangles by then.
#include <memory>
#include <optional>
#include <vector>

#include "renderer/geometry/PolygonMesh.h"
#include "renderer/geometry/Shape.h"

namespace ribfarm::geometry {

class TessellatedSurface final : public Shape {
 public:
  TessellatedSurface(rib::Request mesh, const state::Attributes& attributes, const rib::DiagnosticSink& sink)
      : request_(std::move(mesh)), mesh_(makePolygonMesh(request_, attributes, sink)) {}
  bool valid() const { return mesh_ != nullptr; }
  // The mesh as a request, until the surface is attached (then without its face lists).
  const rib::Request& request() const { return request_; }
  PolygonMesh& mesh() const { return static_cast<PolygonMesh&>(*mesh_); }
  unsigned attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) override {
    const unsigned id = mesh_->attach(device, scene, toScene);
    releaseFaces();
    return id;
  }
  bool canDeform() const override { return true; }
  // The same grid (the PointsPolygons' faces over the same vertices): where a sample's quads
  // were split along other diagonals, the first sample's triangles serve every sample.
  bool sameTopology(const Shape& other) const override {
    const auto* o = dynamic_cast<const TessellatedSurface*>(&other);
    return o && o->request_.args == request_.args;
  }
  unsigned attachDeforming(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                           std::span<const Shape* const> samples, const MotionSteps& steps) override {
    std::vector<const Shape*> meshes;
    for (const Shape* s : samples) meshes.push_back(static_cast<const TessellatedSurface*>(s)->mesh_.get());
    const unsigned id = mesh_->attachDeforming(device, scene, toScene, meshes, steps);
    releaseFaces();
    return id;
  }
  void surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds needs) const override {
    mesh_->surface(hit, out, needs);
  }
  SurfaceNeeds sameEverywhere() const override { return mesh_->sameEverywhere(); }

 private:
  void releaseFaces() { std::vector<rib::Arg>().swap(request_.args); }

  rib::Request request_;  // the PointsPolygons the surface became
  std::unique_ptr<Shape> mesh_;
};

// A float variable for a tessellated mesh ("P", "vertex point"; "N", "vertex normal").
inline rib::Parameter floatVariable(std::string name, const char* declaration, rib::FloatArray values) {
  rib::Parameter p;
  p.name = std::move(name);
  p.decl = *rib::parseDeclaration(declaration);
  p.token = rib::declarationText(p.decl) + " " + p.name;
  p.value = std::move(values);
  return p;
}

// RISpec's default texture coordinates for a patch or NuPatch tessellated on a gridU x gridV
// grid: the surface's (u, v) over [0,1]^2, mapped bilinearly through TextureCoordinates
// (which gives (s, t) at the four corners of parameter space). Without them the mesh would
// report each triangle's barycentrics as u, v and s, t.
inline rib::Parameter gridTextureCoordinates(const state::Attributes& a, int gridU, int gridV) {
  const auto& c = a.textureCoordinates;  // s1 t1 (u0 v0), s2 t2 (u1 v0), s3 t3 (u0 v1), s4 t4 (u1 v1)
  rib::FloatArray st;
  st.reserve(size_t(gridU) * size_t(gridV) * 2);
  for (int gv = 0; gv < gridV; ++gv) {
    float v = float(gv) / float(gridV - 1);
    for (int gu = 0; gu < gridU; ++gu) {
      float u = float(gu) / float(gridU - 1);
      for (int k = 0; k < 2; ++k)
        st.push_back((1 - u) * (1 - v) * c[size_t(k)] + u * (1 - v) * c[size_t(2 + k)] + (1 - u) * v * c[size_t(4 + k)] +
                     u * v * c[size_t(6 + k)]);
    }
  }
  return floatVariable("st", "vertex float[2]", std::move(st));
}

// A patch's control points: "P", or homogeneous "Pw" (divided after evaluation).
struct ControlPoints {
  const rib::FloatArray* values = nullptr;
  int components = 3;  // 4 for "Pw"
};
// nullopt unless there are exactly `count` of them.
inline std::optional<ControlPoints> controlPoints(const rib::Request& r, size_t count) {
  const rib::Parameter* P = r.param("P");
  const rib::Parameter* Pw = P ? nullptr : r.param("Pw");
  const rib::Parameter* positions = P ? P : Pw;
  ControlPoints c{positions ? positions->floats() : nullptr, Pw ? 4 : 3};
  if (!c.values || c.values->size() != count * size_t(c.components)) return std::nullopt;
  return c;
}

// The control points as positions (divided by w), for judging a surface's size.
inline std::vector<Vec3f> controlPositions(const ControlPoints& c) {
  std::vector<Vec3f> out;
  const rib::FloatArray& v = *c.values;
  for (size_t i = 0; i + size_t(c.components) <= v.size(); i += size_t(c.components)) {
    float w = c.components == 4 && v[i + 3] != 0 ? v[i + 3] : 1.f;
    out.push_back(Vec3f{v[i], v[i + 1], v[i + 2]} / w);
  }
  return out;
}

// The PointsPolygons of quads over a gridU x gridV grid of vertices (u varying fastest).
inline rib::Request gridMesh(int gridU, int gridV, const rib::SourceLocation& where) {
  rib::Request out;
  out.id = rib::RequestId::PointsPolygons;
  out.where = where;
  rib::IntArray nverts, verts;
  for (int gv = 0; gv + 1 < gridV; ++gv)
    for (int gu = 0; gu + 1 < gridU; ++gu) {
      int a = gv * gridU + gu;
      nverts.push_back(4);
      verts.insert(verts.end(), {a, a + 1, a + gridU + 1, a + gridU});
    }
  out.args = {std::move(nverts), std::move(verts)};
  return out;
}

}  // namespace ribfarm::geometry
