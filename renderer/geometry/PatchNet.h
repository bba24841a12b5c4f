#pragma once
// A mesh's faces as a net of quad patches that share corner points, diced into triangles so
// that neighbouring patches agree on every shared vertex: each edge (named by its two corner
// points) gets one segment count, from its length on the image, and its vertices are made
// once; a patch is diced on a grid as fine as its finer opposite edges, and the grid's
// boundary points are joined to the edge's vertices (the nearest at or before them), so
// coarser edges leave degenerate triangles that are dropped, never a crack. Every vertex is
// made (and so later displaced) once, by the first patch that reaches it.
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "renderer/geometry/Tessellation.h"

namespace ribfarm::geometry {

// A patch's corner points, counter-clockwise in its parameters: (0,0), (1,0), (1,1), (0,1).
using NetPatch = std::array<uint32_t, 4>;

struct DicedNet {
  // Where a point is in a patch's parameters.
  struct Site {
    uint32_t patch;
    float a, b;
  };
  std::vector<Site> vertices;                     // each vertex in the patch that made it
  std::vector<std::array<uint32_t, 3>> triangles; // vertices, counter-clockwise like the patches
  std::vector<Site> corners;                      // 3 a triangle: its vertices in its own patch
  std::vector<int> patchSegments;                 // per patch: the grid's segments along its longer side
};

// The sides of a patch: 0 (0,0)-(1,0), 1 (1,0)-(1,1), 2 (0,1)-(1,1), 3 (0,0)-(0,1).
// `sidePixels(patch, side)`: the side's length on the image (infinite or NaN: as fine as allowed).
// Edges are cut into pieces of about `pixelsPerSegment`, at most `maxSegments` an edge; the
// pieces grow until the net has at most `maxVertices` vertices. Each edge's count then goes
// through `tessellation.chosen()` (a deforming primitive's later samples take the first's).
DicedNet diceNet(std::span<const NetPatch> patches, const std::function<float(size_t, int)>& sidePixels,
                 float pixelsPerSegment, int maxSegments, size_t maxVertices, const Tessellation& tessellation);

}  // namespace ribfarm::geometry
