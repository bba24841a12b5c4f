#include "CameraSampler.h"

namespace ribfarm::render {

CameraSampler::CameraSampler(const Camera& camera, int frame, int xSamples, int ySamples, bool lens, bool moving)
    : camera_(camera), frame_(frame), frameHash_(SampleKey::hashFrame(frame)), xs_(xSamples), ys_(ySamples),
      lens_(lens), moving_(moving) {}

void CameraSampler::row(int y, int x0, int x1, std::span<CameraRay> rays, SamplePosition* positions) const {
  // Locals, not members: stores into the rays cannot then alias them, so the loop keeps them
  // in registers.
  const int xs = xs_, ys = ys_, frame = frame_;
  const uint32_t n = uint32_t(xs * ys);
  const bool lens = lens_, moving = moving_;
  const float fxs = float(xs), fys = float(ys);
  size_t i = 0;
  for (int px = x0; px < x1; ++px) {
    const uint64_t pixelHash = SampleKey::hashPixel(frameHash_, px, y);
    // Lens and time samples, each stratified over the pixel's samples (a Latin hypercube
    // with the pixel grid), from a seed of the pixel's own.
    const uint64_t strata = lens || moving ? SampleKey::hashSample(pixelHash, ~0u) : 0;
    for (uint32_t k = 0, r = 0, column = 0; k < n; ++k, ++i, column = column + 1 < uint32_t(xs) ? column + 1 : (++r, 0)) {
      const uint64_t seed = SampleKey::hashSample(pixelHash, k);
      const float rx = float(px) + (float(column) + sample1D(seed, kPixelX)) / fxs;
      const float ry = float(y) + (float(r) + sample1D(seed, kPixelY)) / fys;
      const float time = moving ? stratified1D(strata, seed, k, n, kTime) : 0.f;
      CameraRay& out = rays[i];
      out.ray = lens ? camera_.generate(rx, ry, stratified1D(strata, seed, k, n, kLensU), stratified1D(strata, seed, k, n, kLensV), time)
                     : camera_.generate(rx, ry, 0, 0, time);
      out.key = {frame, px, y, k};
      positions[i] = {rx, ry};
    }
  }
}

}  // namespace ribfarm::render
