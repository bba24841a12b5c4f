#pragma once
// SubdivisionMesh diced for displacement: the Catmull-Clark limit surface (Embree's, with
// the mesh's creases, corners, holes and boundary rule) evaluated on a PatchNet. An all-quad
// mesh is one patch a face; a mesh with other faces has every face cut into quads at its
// edges' midpoints and centre, as Catmull-Clark's first step cuts it, so that a quad next to
// a triangle shares the triangle's half edges. The shader sees the limit surface's P, N,
// dPdu and dPdv, u and v Embree's face parameters (s and t the same, as undiced hits report
// them) and the vertex colour "Cs".
#include <embree3/rtcore.h>

#include <optional>

#include "renderer/geometry/DicedSurface.h"
#include "renderer/geometry/Tessellation.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/state/Attributes.h"

namespace ribfarm::geometry {

// `device` evaluates the limit surface; `pixelsPerSegment` the micropolygons' side on the image.
std::optional<DicedSurface> diceSubdivision(const rib::Request& request, const state::Attributes& attributes,
                                            const rib::DiagnosticSink& sink, const Tessellation& tessellation,
                                            float pixelsPerSegment, RTCDevice device);

}  // namespace ribfarm::geometry
