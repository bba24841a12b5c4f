#pragma once
// True displacement: a primitive under a displacement shader, diced into micropolygons of
// about ShadingRate pixels (geometry::diceForDisplacement), its points shaded in batches
// by the displacement shader as camera hits are (the same ShadingGlobals and ShadingContext,
// with no scene to trace yet: trace() sees nothing and shadows let everything through; the
// primitive's variables reach parameters of the same names, as at hits), P moved, the normals taken from the moved mesh, and the mesh handed to Embree. What the
// displacement reaches is measured against `Attribute "displacementbound"` and a primitive
// that exceeds it is warned about once, with the measured bound, at its RIB line. A moved
// point that is not finite, or that goes further than kFarthestDisplacement times the mesh's
// size, stays where it was (warned too): no NaN or infinity reaches Embree.
#include <memory>

#include "renderer/geometry/Shape.h"
#include "renderer/geometry/Tessellation.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/shading/FrameShading.h"

namespace ribfarm::render {

inline constexpr float kFarthestDisplacement = 1e4f;

// The displaced surface of `request` placed by `objectToWorld` (the mesh is in object space,
// as the primitive's other shapes are), shaded as `shading` says (its displacement shader
// set); `flipNormals` as SceneObject's. `objectReach` is set to the farthest any point
// moved, in object space. nullptr when the primitive cannot be diced, after reporting.
std::unique_ptr<geometry::Shape> displacedSurface(const rib::Request& request, const state::Attributes& a,
                                                  const state::Matrix4& objectToWorld, const geometry::Tessellation& tessellation,
                                                  const shading::ObjectShading& shading, const shading::FrameShading& frame,
                                                  bool flipNormals, const rib::DiagnosticSink& sink, float& objectReach);

}  // namespace ribfarm::render
