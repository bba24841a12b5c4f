#pragma once
// Polygon meshes the way a modeler exports them: vertex positions, faces as vertex-index
// loops (PointsPolygons), large faces tessellated into grids of triangles sharing their
// vertices, so that the city has the thesis's polygon density. z is up.
#include <cstdint>
#include <string>
#include <vector>

namespace ribfarm::thesis {

struct Vec3 {
  float x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }

// The surface a mesh carries: the thesis's shader names.
enum class Material { Stucco, Brick, BlueMarble };

struct Mesh {
  Material material = Material::Stucco;
  std::vector<int32_t> faceSizes;  // nvertices of RiPointsPolygons
  std::vector<int32_t> indices;    // vertices
  std::vector<float> P;            // xyz per vertex

  int32_t vertexCount() const { return int32_t(P.size() / 3); }
  int32_t addVertex(Vec3 p);
  void addFace(std::initializer_list<int32_t> loop);
};

// A truncated pyramid (a box when top equals base): axis-aligned base rectangle at z0, top
// rectangle at z1; the four sides and the top as one closed grid of triangles with cells
// about `cell` across; no bottom (it stands on something).
struct Rect {
  float x0, y0, x1, y1;
};
void addFrustum(Mesh& m, Rect base, Rect top, float z0, float z1, float cell);

// A flight of `steps` steps whose bottom front edge is centred on `foot`, climbing `rise`
// over a horizontal `run` into the building from the side it faces: each step a riser and a
// tread quad sharing their edges, and one side wall each side (the step profile).
enum class Facing { South, North, East, West };  // South: on the -y side, climbing toward +y
void addStairs(Mesh& m, Vec3 foot, float width, float run, float rise, int steps, Facing facing);

}  // namespace ribfarm::thesis
