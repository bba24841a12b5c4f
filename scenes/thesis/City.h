#pragma once
// The open-air city standing in for the thesis's Aztec site: stepped pyramids with stairs
// and temples on top, platforms along an avenue, walls around a plaza, and compounds of low
// buildings around it, z up, metres. Deterministic for a seed. In the thesis's size class
// (87,006 polygons in 546 PointsPolygons meshes, 56,585 vertices): with the default seed
// 88,085 polygons in 540 meshes (and the ground polygon), 51,885 vertices.
#include <cstdint>
#include <vector>

#include "scenes/thesis/MeshBuilder.h"

namespace ribfarm::thesis {

// A pyramid as the tests need it: its footprint and height (to find its shadow).
struct PyramidInfo {
  Rect base;
  float height;
};

struct City {
  std::vector<Mesh> meshes;
  std::vector<PyramidInfo> pyramids;  // the first is the main pyramid
  float groundHalfSize = 1500;        // the ground plane spans +-this in x and y

  int64_t polygonCount() const;
  int64_t vertexCount() const;
};

City buildCity(uint32_t seed);

// Writes the city through the RenderMan C API (between RiBegin and RiEnd of an archive):
// the ground plane (casting no shadows), then each mesh with its surface.
void emitCity(const City& city);

}  // namespace ribfarm::thesis
