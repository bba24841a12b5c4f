#pragma once
// Polygon, GeneralPolygon, PointsPolygons and PointsGeneralPolygons diced for displacement.
// Each face's triangles are cut into three quads (corner, edge midpoints, centre) that form
// a PatchNet over the whole mesh, so faces sharing vertices share their diced edges (vertices
// at one position are welded first: an unwelded mesh's faces share them too). The
// shader sees N (the primitive's "N", else the faces' normals averaged where faces meet),
// u and v the barycentric coordinates in the face's triangle (as an undiced polygon's hits
// report them) with dPdu = P1 - P0 and dPdv = P2 - P0; the variables stay facevarying, so
// texture seams stay seams while the positions across them are shared, and a vertex where
// faces disagree on a variable gets a seam corner for each further face (DicedSurface.h).
#include <optional>

#include "renderer/geometry/DicedSurface.h"
#include "renderer/geometry/Tessellation.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/state/Attributes.h"

namespace ribfarm::geometry {

// `pixelsPerSegment` the micropolygons' side on the image, `tessellation` placed at the primitive.
std::optional<DicedSurface> dicePolygons(const rib::Request& request, const state::Attributes& attributes,
                                         const rib::DiagnosticSink& sink, const Tessellation& tessellation,
                                         float pixelsPerSegment);

}  // namespace ribfarm::geometry
