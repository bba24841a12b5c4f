#pragma once
// A RIB geometric primitive as Embree geometry. The scene builder makes one Shape per
// primitive, attaches it to an Embree scene, and asks it to complete every hit.
//
// Conventions every shape follows:
// - attach() builds the geometry in scene space: object space mapped by `toScene` (the
//   primitive's object-to-world matrix, or object-to-definition inside an ObjectBegin).
//   Meshes transform their vertices; analytic shapes (quadrics) keep the matrix and its
//   inverse and intersect in object space, reporting results in scene space.
// - Ng is the normal RISpec defines for "outside" orientation, carried to scene space with
//   the inverse transpose: quadrics point away from their axis or centre, parametric
//   surfaces along dPdu x dPdv, polygons along (P1-P0) x (P2-P1) of their first corner that
//   is not degenerate. The integrator flips it for Orientation/ReverseOrientation and for a
//   transform that changes handedness; shapes never do.
// - Degenerate input (zero area, zero radius, thetamax 0, collinear points) produces no hit,
//   never a NaN and never a crash.
#include <embree3/rtcore.h>

#include <memory>
#include <span>

#include "renderer/geometry/MotionSteps.h"
#include "renderer/geometry/SurfaceHit.h"
#include "renderer/geometry/Tessellation.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/Request.h"
#include "renderer/state/Attributes.h"
#include "renderer/state/Transform.h"

namespace ribfarm::geometry {

class Shape {
 public:
  virtual ~Shape() = default;
  // Creates, commits and attaches the Embree geometry; returns its geometry id in `scene`.
  // Returns RTC_INVALID_GEOMETRY_ID when there is nothing to intersect (all faces degenerate).
  virtual unsigned attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) = 0;
  // Deformation motion blur: `samples` are the primitive's shapes at its motion times (this
  // shape first), blended into Embree time steps by `steps`. Families that can deform
  // override both; the others attach their first sample (the caller warns).
  virtual bool canDeform() const { return false; }
  virtual bool sameTopology(const Shape&) const { return false; }
  virtual unsigned attachDeforming(RTCDevice device, RTCScene scene, const state::Matrix4& toScene,
                                   std::span<const Shape* const> /*samples*/, const MotionSteps& /*steps*/) {
    return attach(device, scene, toScene);
  }
  // Fills `out` for a hit on this shape: at least what `needs` asks for (SurfaceHit.h).
  virtual void surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds needs) const = 0;
  // The parts of a hit that are the same at every point of this shape, which a hit then need
  // not ask it for: kNeedsColors when it has no "Cs" or "Os" of its own (the attribute colour
  // and opacity hold, and SurfaceHit's hasCs and hasOs are false), kNeedsVariables when it has
  // no user variables.
  virtual SurfaceNeeds sameEverywhere() const { return 0; }
};

// The shape for a primitive request, or nullptr after reporting (through `sink`, naming the
// request) why it cannot be rendered. `attributes` gives the colour and opacity defaults
// and the basis for patches; `tessellation` how finely curved surfaces are cut.
std::unique_ptr<Shape> makeShape(const rib::Request& request, const state::Attributes& attributes,
                                 const rib::DiagnosticSink& sink, const Tessellation& tessellation = {});

// The families, each in its own files.
std::unique_ptr<Shape> makeQuadric(const rib::Request& request, const state::Attributes& attributes,
                                   const rib::DiagnosticSink& sink);
std::unique_ptr<Shape> makePolygonMesh(const rib::Request& request, const state::Attributes& attributes,
                                       const rib::DiagnosticSink& sink);
std::unique_ptr<Shape> makePatchMesh(const rib::Request& request, const state::Attributes& attributes,
                                     const rib::DiagnosticSink& sink, const Tessellation& tessellation);
// `tessellation` sets how finely Embree cuts the limit surface it intersects (SubdivisionSurface.h);
// nullptr for a mesh that is only evaluated (SubdivisionSurface::limit), never traced.
std::unique_ptr<Shape> makeSubdivisionMesh(const rib::Request& request, const state::Attributes& attributes,
                                           const rib::DiagnosticSink& sink, const Tessellation* tessellation);
std::unique_ptr<Shape> makeCurves(const rib::Request& request, const state::Attributes& attributes,
                                  const rib::DiagnosticSink& sink);
std::unique_ptr<Shape> makeNuPatch(const rib::Request& request, const state::Attributes& attributes,
                                   const rib::DiagnosticSink& sink, const Tessellation& tessellation);
std::unique_ptr<Shape> makePoints(const rib::Request& request, const state::Attributes& attributes,
                                  const rib::DiagnosticSink& sink);
std::unique_ptr<Shape> makeBlobby(const rib::Request& request, const state::Attributes& attributes,
                                  const rib::DiagnosticSink& sink, const Tessellation& tessellation);

}  // namespace ribfarm::geometry
