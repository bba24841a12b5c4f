#pragma once
// Shading reuse on camera rays, as a REYES hider shades: once per ShadingRate area of a
// surface, the result shared by every camera sample that hits there. A triangle's barycentric
// square is cut into 2^levelU x 2^levelV cells, the levels chosen at each sample from its hit
// point's distance and the triangle's edges there, so that a cell's sides span about
// sqrt(ShadingRate) pixels on screen (as a texture's MIP level is chosen: samples at different
// distances use different levels). A cell is shaded at its centre (ShadingInterpolation
// "constant") or at its corners, blended bilinearly at each sample ("smooth"). A cached value
// is a function of its key (geometry, triangle, levels, cell or corner) alone, random numbers
// included (cellSampleKey), so any bucket, thread or worker that shades a cell gets the same
// bits, whichever sample asked first.
#include <cstdint>
#include <functional>
#include <optional>

#include "renderer/core/SampleHash.h"
#include "renderer/core/Vector.h"
#include "renderer/state/Options.h"

namespace ribfarm::render {

using core::Vec3f;

// How camera rays may reuse shading in one frame. `eye` is the point every camera ray leaves
// from: reuse needs one (a pinhole camera, no motion; Camera::pinhole()).
struct ShadingReuse {
  bool on = false;
  Vec3f eye;
  int samplesPerPixel = 1;
  int frame = 0;
  float pixelSize = 1;  // FrameShading::pixelSize(): world size of a pixel at unit distance
};

// Option "render" "shadingreuse": 0 turns reuse off (per-sample shading, for comparisons).
bool shadingReuseOption(const state::Options& o);

// A shading cell's (or, for "smooth", a cell corner's) identity.
struct CellKey {
  uint32_t geomID = 0, primID = 0;
  uint32_t i = 0, j = 0;  // the cell, or the corner, along the first and second barycentric
  uint8_t levelU = 0, levelV = 0;
  bool corner = false;
  bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
  size_t operator()(const CellKey& k) const;
};

// The levels of the cells of a triangle P(b1, b2) = p0 + b1 e1 + b2 e2 at its point P, for
// `rate` (pixels of area a cell covers), seen from `eye` with pixels of `pixelSize` at unit
// distance.
struct CellLevels {
  int u = 0, v = 0;
};
CellLevels cellLevels(Vec3f e1, Vec3f e2, Vec3f P, Vec3f eye, float pixelSize, float rate);

// Where barycentrics (b1, b2) fall at `level`: the cell, and the position inside it in [0,1].
struct CellPosition {
  uint32_t i, j;
  float fu, fv;
};
CellPosition cellPosition(float b1, float b2, CellLevels levels);

// The barycentrics a key is shaded at: the cell's centre, or the corner; moved onto the
// triangle's long edge where it lies outside the triangle.
struct Barycentrics {
  float b1, b2;
};
Barycentrics canonicalPoint(const CellKey& key);

// The sample key of a cell's shading (its random() and area-light samples).
core::SampleKey cellSampleKey(int frame, const CellKey& key);

}  // namespace ribfarm::render
