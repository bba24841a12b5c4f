#pragma once
// The camera samples of a frame: for each pixel its PixelSamples xs x ys positions, stratified
// and jittered, with lens and time samples when the scene needs them, and the camera ray of
// each. Every value derives from (frame, pixel, sample index) alone (SampleHash.h), so any
// split of the image into buckets, threads or hosts makes the same samples.
#include <cstdint>
#include <span>

#include "renderer/render/Camera.h"
#include "renderer/render/Integrator.h"

namespace ribfarm::render {

struct SamplePosition {
  float x, y;  // raster position
};

class CameraSampler {
 public:
  // `lens` and `moving`: whether rays need lens and time samples (depth of field, motion).
  CameraSampler(const Camera& camera, int frame, int xSamples, int ySamples, bool lens, bool moving);

  int perPixel() const { return xs_ * ys_; }
  // The samples of pixels [x0, x1) of row y, pixel by pixel: perPixel() entries each.
  void row(int y, int x0, int x1, std::span<CameraRay> rays, SamplePosition* positions) const;

 private:
  const Camera& camera_;
  int frame_;
  uint64_t frameHash_;
  int xs_, ys_;
  bool lens_, moving_;
};

}  // namespace ribfarm::render
