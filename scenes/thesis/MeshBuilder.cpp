#include "scenes/thesis/MeshBuilder.h"

#include <algorithm>
#include <cmath>

namespace ribfarm::thesis {

int32_t Mesh::addVertex(Vec3 p) {
  P.insert(P.end(), {p.x, p.y, p.z});
  return vertexCount() - 1;
}

void Mesh::addFace(std::initializer_list<int32_t> loop) {
  faceSizes.push_back(int32_t(loop.size()));
  indices.insert(indices.end(), loop);
}

namespace {

float length(Vec3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

}  // namespace

void addFrustum(Mesh& m, Rect base, Rect top, float z0, float z1, float cell) {
  // One closed surface, as a modeler's mesh is: the four sides as a ring of rows whose
  // vertices are shared around the corners, and the top as a grid sharing the ring's last row.
  int nx = std::max(1, int(std::ceil((base.x1 - base.x0) / cell)));
  int ny = std::max(1, int(std::ceil((base.y1 - base.y0) / cell)));
  float slant = length(Vec3{top.x0 - base.x0, 0, z1 - z0});
  int nz = std::max(1, int(std::ceil(slant / cell)));
  // A point on the rectangle's perimeter, k in [0, 2 * (nx + ny)), counterclockwise from (x0, y0).
  auto perimeter = [&](const Rect& r, int k, float z) {
    float fx = r.x1 - r.x0, fy = r.y1 - r.y0;
    if (k < nx) return Vec3{r.x0 + fx * float(k) / float(nx), r.y0, z};
    k -= nx;
    if (k < ny) return Vec3{r.x1, r.y0 + fy * float(k) / float(ny), z};
    k -= ny;
    if (k < nx) return Vec3{r.x1 - fx * float(k) / float(nx), r.y1, z};
    k -= nx;
    return Vec3{r.x0, r.y1 - fy * float(k) / float(ny), z};
  };
  int around = 2 * (nx + ny);
  int32_t first = m.vertexCount();
  for (int j = 0; j <= nz; ++j) {
    float s = float(j) / float(nz);
    for (int k = 0; k < around; ++k) {
      Vec3 below = perimeter(base, k, z0), above = perimeter(top, k, z1);
      m.addVertex(below + (above - below) * s);
    }
  }
  auto ring = [&](int k, int j) { return first + int32_t(j * around + (k % around)); };
  for (int j = 0; j < nz; ++j) {
    for (int k = 0; k < around; ++k) {
      m.addFace({ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)});
      m.addFace({ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)});
    }
  }
  // The top: grid point (i, j) is the ring's top-row vertex on the border, new inside.
  int32_t inner = m.vertexCount();
  for (int j = 1; j < ny; ++j) {
    for (int i = 1; i < nx; ++i) {
      m.addVertex({top.x0 + (top.x1 - top.x0) * float(i) / float(nx), top.y0 + (top.y1 - top.y0) * float(j) / float(ny), z1});
    }
  }
  auto grid = [&](int i, int j) {
    if (j == 0) return ring(i, nz);
    if (i == nx) return ring(nx + j, nz);
    if (j == ny) return ring(nx + ny + (nx - i), nz);
    if (i == 0) return ring(2 * nx + ny + (ny - j), nz);
    return inner + int32_t((j - 1) * (nx - 1) + (i - 1));
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      m.addFace({grid(i, j), grid(i + 1, j), grid(i + 1, j + 1)});
      m.addFace({grid(i, j), grid(i + 1, j + 1), grid(i, j + 1)});
    }
  }
}

void addStairs(Mesh& m, Vec3 foot, float width, float run, float rise, int steps, Facing facing) {
  Vec3 forward, side;
  switch (facing) {
    case Facing::South: forward = {0, 1, 0}, side = {1, 0, 0}; break;
    case Facing::North: forward = {0, -1, 0}, side = {-1, 0, 0}; break;
    case Facing::East: forward = {-1, 0, 0}, side = {0, 1, 0}; break;
    case Facing::West: forward = {1, 0, 0}, side = {0, -1, 0}; break;
  }
  float depth = run / float(steps), height = rise / float(steps);
  // The step profile: up, in, up, in, ... 2 * steps + 1 points from the foot.
  std::vector<Vec3> profile;
  for (int k = 0; k < steps; ++k) {
    profile.push_back(forward * (depth * float(k)) + Vec3{0, 0, height * float(k)});
    profile.push_back(forward * (depth * float(k)) + Vec3{0, 0, height * float(k + 1)});
  }
  profile.push_back(forward * run + Vec3{0, 0, rise});
  Vec3 left = foot - side * (width / 2), right = foot + side * (width / 2);
  int32_t first = m.vertexCount();
  for (Vec3 p : profile) {
    m.addVertex(left + p);
    m.addVertex(right + p);
  }
  for (int32_t k = 0; k + 1 < int32_t(profile.size()); ++k) {
    m.addFace({first + 2 * k, first + 2 * k + 1, first + 2 * k + 3, first + 2 * k + 2});
  }
  // Side walls: the profile closed along the ground back under the top step.
  for (int wall = 0; wall < 2; ++wall) {
    Vec3 edge = wall == 0 ? left : right;
    int32_t back = m.addVertex(edge + forward * run);
    m.faceSizes.push_back(int32_t(profile.size()) + 1);
    for (int32_t k = 0; k < int32_t(profile.size()); ++k) m.indices.push_back(first + 2 * k + wall);
    m.indices.push_back(back);
  }
}

}  // namespace ribfarm::thesis
