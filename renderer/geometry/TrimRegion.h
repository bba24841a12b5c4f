#pragma once
// TrimCurve (RISpec 5.4): loops of rational B-spline curves in a NuPatch's (u, v) parameter
// space that cut regions out of it. "Inside" follows the odd winding (even-odd) rule; by
// default the inside is removed, Attribute "trimcurve" "sense" "outside" removes the rest.
// The loops are evaluated into polylines once; a hit is refused by an Embree filter when its
// (u, v) falls in the removed region, so a trim edge is as sharp as the polyline, whatever
// the tessellation of the surface.
#include <memory>
#include <optional>
#include <vector>

#include "renderer/geometry/Shape.h"
#include "renderer/geometry/TessellatedSurface.h"

namespace ribfarm::geometry {

class TrimRegion {
 public:
  // The region of the current trim curve; nullopt (after a warning naming the TrimCurve) when
  // its data do not make a curve.
  static std::optional<TrimRegion> fromAttributes(const state::Attributes& attributes, const rib::DiagnosticSink& sink);

  bool removes(double u, double v) const;

 private:
  struct Edge {
    double u0, v0, u1, v1;
  };
  std::vector<Edge> edges_;
  bool removeInside_ = true;
};

// Where the vertices of a NuPatch's grid mesh lie in (u, v).
struct GridParameters {
  int gridU;
  double u0, u1;
  int gridV;
  double v0, v1;
};

// A tessellated NuPatch with its trim region applied to every hit (camera, shadow and traced rays).
class TrimmedSurface final : public Shape {
 public:
  TrimmedSurface(std::unique_ptr<TessellatedSurface> surface, TrimRegion region, GridParameters grid);
  unsigned attach(RTCDevice device, RTCScene scene, const state::Matrix4& toScene) override;
  void surface(const HitRecord& hit, SurfaceHit& out, SurfaceNeeds needs) const override {
    surface_->surface(hit, out, needs);
  }
  SurfaceNeeds sameEverywhere() const override { return surface_->sameEverywhere(); }

  // Whether the hit at barycentrics (b1, b2) of triangle `prim` is trimmed away.
  bool removes(unsigned prim, float b1, float b2) const;

  // What it was made of (a displaced NuPatch moves the grid and trims it alike).
  const TessellatedSurface& tessellated() const { return *surface_; }
  const TrimRegion& region() const { return region_; }
  const GridParameters& grid() const { return grid_; }

 private:
  std::unique_ptr<TessellatedSurface> surface_;
  TrimRegion region_;
  GridParameters grid_;
};

}  // namespace ribfarm::geometry
