#pragma once
// Patch and PatchMesh (RISpec 5.4): bilinear and bicubic patches in every Basis, with
// periodic wrapping, tessellated into a polygon mesh. The tessellated mesh is an ordinary
// PointsPolygons request with the patch's variables carried over (vertex and varying
// values evaluated at the grid, uniform per patch), so one mesh implementation serves both.
#include "Shape.h"

namespace ribfarm::render {

// Grid vertices along each edge of one patch: fine enough that a patch of a few hundred
// pixels shows no facets.
inline constexpr int kPatchTessellation = 16;

}  // namespace ribfarm::render
