#pragma once
// A primitive cut into a mesh fine enough to displace: micropolygons of about ShadingRate
// pixels on the image (Tessellation::diced), as a DicedSurface in object space. Surfaces
// (quadrics, patches, NuPatch) become grids with "vertex point P", texture coordinates and
// the primitive's other variables as vertex values; polygon and subdivision meshes (and a
// Blobby's iso-surface mesh) are diced face by face without cracks (DicedPolygons.h,
// DicedSubdivision.h). The renderer moves its P by the displacement shader and
// ray traces the moved mesh. The mesh depends on the camera and the primitive alone, never
// on threads or buckets.
#include <embree3/rtcore.h>

#include <optional>

#include "renderer/geometry/DicedSurface.h"
#include "renderer/geometry/Tessellation.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/Request.h"
#include "renderer/state/Attributes.h"

namespace ribfarm::geometry {

// The most vertices a diced primitive gets: a grid of Tessellation::kMaxDicedSide a side.
inline constexpr size_t kMaxDicedVertices = size_t(Tessellation::kMaxDicedSide) * size_t(Tessellation::kMaxDicedSide);

// Whether a primitive of this request's family can be diced (quadrics, patches, patch meshes,
// NuPatch, polygons, subdivision meshes, blobbies); curves and points keep displacement as bump.
bool dicedForDisplacement(const rib::Request& request);

// The diced surface of `request` under `tessellation` (the frame's camera placed at the
// primitive), or nullopt after reporting (through `sink`) why there is none. `device`
// evaluates subdivision surfaces.
std::optional<DicedSurface> diceForDisplacement(const rib::Request& request, const state::Attributes& attributes,
                                                const rib::DiagnosticSink& sink, const Tessellation& tessellation,
                                                RTCDevice device);

}  // namespace ribfarm::geometry
