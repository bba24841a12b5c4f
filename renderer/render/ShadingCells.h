#pragma once
// Shading reuse on camera rays, as a REYES hider shades: once per ShadingRate area of a surface
// on screen, the result shared by the camera samples that hit it there. The image is cut into
// square cells of sqrt(ShadingRate) pixels a side (a grid per rate, from one origin near the
// raster's); a cell is shaded where a camera ray through its centre hits ("constant"), or through
// its corners, blended bilinearly at each sample ("smooth"). A sample takes a cell's shading
// only where its own hit lies on the same surface as the cell's rays' (sameSurface(): the same
// geometry, facing the same way, at about the same distance); the others, at silhouettes,
// creases and where the cell's ray hit something else, are shaded on their own. A cached value
// is a function of its key (rate, cell or corner) alone, random numbers included
// (cellSampleKey), so any bucket, thread or worker that shades a cell gets the same bits,
// whichever sample asked first.
#include <embree3/rtcore.h>

#include <cstdint>

#include "renderer/core/SampleHash.h"
#include "renderer/core/Vector.h"
#include "renderer/state/Options.h"

namespace ribfarm::render {

using core::Vec3f;
class Camera;

// How camera rays may reuse shading in one frame; `camera` makes the cells' rays. Reuse needs
// those to be the camera rays of samples there: no depth of field, no motion.
struct ShadingReuse {
  bool on = false;
  const Camera* camera = nullptr;
  int samplesPerPixel = 1;
  int frame = 0;
  // FrameShading's: the world size of a pixel at unit distance (perspective) or anywhere.
  float pixelSize = 1;
  bool perspective = true;
};

// Option "render" "shadingreuse": on by default, as a REYES hider shades; 0 shades every sample.
bool shadingReuseOption(const state::Options& o);

// The rate cells use for a ShadingRate: at most kMaxCellRate (cells of 32 x 32 pixels, beyond
// which a surface's shading hardly stays the same), 1 for NaN.
inline constexpr float kMaxCellRate = 1024;
float cellRate(float shadingRate);

// A shading cell's (or, for "smooth", a cell corner's) identity.
struct CellKey {
  int32_t x = 0, y = 0;  // the cell, or the corner, in units of the cell's side
  float rate = 1;        // ShadingRate: the side is sqrt(rate) pixels
  bool corner = false;
  uint8_t layer = 0;     // which hit along its ray: 0 the first, more behind transparent ones
  bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
  size_t operator()(const CellKey& k) const;
};

// The cell of raster position (rx, ry) at `rate`, and the position inside it in [0, 1).
struct CellPosition {
  int32_t x, y;
  float fu, fv;
};
CellPosition cellPosition(float rx, float ry, float rate);

// The raster position of a key's ray: the cell's centre, or the corner.
struct RasterPoint {
  float x, y;
};
RasterPoint cellRaster(const CellKey& key);

// The sample key of a cell's shading (its random() and area-light samples).
core::SampleKey cellSampleKey(int frame, const CellKey& key);

// What a sample's hit is compared with: a cell's ray's hit.
struct CellHit {
  unsigned instID = RTC_INVALID_GEOMETRY_ID, geomID = RTC_INVALID_GEOMETRY_ID;
  float distance = 0;   // from the eye
  float tolerance = 0;  // how far a sample's distance may differ
  Vec3f Ng;             // the geometric normal in world space, unit length
  bool facing = false;  // whether Ng faces the ray
};
// The cell hit of ray hit rh (not a miss), whose geometric normal in world space is Ng, for
// cells of `rate` in a frame of `reuse`, into `out`; false where the ray grazes the surface
// (its cell is not shared).
bool cellHit(const RTCRayHit& rh, Vec3f Ng, const ShadingReuse& reuse, float rate, CellHit& out);
// Whether a camera sample's hit rh, of world normal Ng, lies on the cell's surface near its hit.
bool sameSurface(const CellHit& cell, const RTCRayHit& rh, Vec3f Ng);

}  // namespace ribfarm::render
