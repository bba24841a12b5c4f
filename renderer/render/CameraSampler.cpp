#include "renderer/render/CameraSampler.h"

namespace ribfarm::render {

using core::SampleKey;

namespace {

// The loop of CameraSampler::row, compiled apart for scenes with lens or time samples and for
// those without: in one loop for both, the compiler computed the strata hashes of every sample
// speculatively (a dozen 64-bit multiplies each) even when no sample used them.
template <bool kStrata>
void sampleRow(const Camera& camera, uint64_t frameHash, int frame, int xs, int ys, bool lens, bool moving, int y,
               int x0, int x1, std::span<CameraRay> rays, SamplePosition* positions) {
  const uint32_t n = uint32_t(xs * ys);
  const float fxs = float(xs), fys = float(ys);
  size_t i = 0;
  for (int px = x0; px < x1; ++px) {
    const uint64_t pixelHash = SampleKey::hashPixel(frameHash, px, y);
    // Lens and time samples are each stratified over the pixel's samples (a Latin hypercube
    // with the pixel grid), from a seed of the pixel's own.
    const uint64_t strata = kStrata ? SampleKey::hashSample(pixelHash, ~0u) : 0;
    for (uint32_t k = 0, r = 0, column = 0; k < n; ++k, ++i, column = column + 1 < uint32_t(xs) ? column + 1 : (++r, 0)) {
      const uint64_t seed = SampleKey::hashSample(pixelHash, k);
      const float rx = float(px) + (float(column) + core::sample1D(seed, core::kPixelX)) / fxs;
      const float ry = float(y) + (float(r) + core::sample1D(seed, core::kPixelY)) / fys;
      CameraRay& out = rays[i];
      if constexpr (kStrata) {
        const float time = moving ? core::stratified1D(strata, seed, k, n, core::kTime) : 0.f;
        out.ray = lens ? camera.generate(rx, ry, core::stratified1D(strata, seed, k, n, core::kLensU),
                                         core::stratified1D(strata, seed, k, n, core::kLensV), time)
                       : camera.generate(rx, ry, 0, 0, time);
      } else {
        out.ray = camera.generate(rx, ry, 0, 0, 0);
      }
      out.key = {frame, px, y, k};
      out.rx = rx;
      out.ry = ry;
      positions[i] = {rx, ry};
    }
  }
}

}  // namespace

CameraSampler::CameraSampler(const Camera& camera, int frame, int xSamples, int ySamples, bool lens, bool moving)
    : camera_(camera), frame_(frame), frameHash_(SampleKey::hashFrame(frame)), xs_(xSamples), ys_(ySamples),
      lens_(lens), moving_(moving) {}

void CameraSampler::row(int y, int x0, int x1, std::span<CameraRay> rays, SamplePosition* positions) const {
  (lens_ || moving_ ? sampleRow<true> : sampleRow<false>)(camera_, frameHash_, frame_, xs_, ys_, lens_, moving_, y, x0, x1,
                                                            rays, positions);
}

}  // namespace ribfarm::render
