#pragma once
// Deterministic random numbers for sampling: each value is a hash of (frame, pixel, sample
// index, dimension) and nothing else, so any split of the image into buckets, threads or
// hosts gives the same samples and therefore bit-identical pixels.
#include <cstdint>

namespace ribfarm::render {

// Dimensions a camera sample uses; shading and lights use later ones.
enum SampleDimension : uint32_t {
  kPixelX = 0, kPixelY = 1, kLensU = 2, kLensV = 3, kTime = 4, kFirstShadingDimension = 8,
};

// A 64-bit finaliser (SplitMix64 / Stafford variant 13): every input bit affects every output bit.
constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

struct SampleKey {
  int32_t frame = 0;
  int32_t x = 0, y = 0;  // pixel (may lie outside the image: filters reach past its edge)
  uint32_t index = 0;    // sample number within the pixel

  constexpr uint64_t seed() const {
    uint64_t h = mix64(uint64_t(uint32_t(frame)) ^ 0x9e3779b97f4a7c15ull);
    h = mix64(h ^ (uint64_t(uint32_t(x)) << 32 | uint32_t(y)));
    return mix64(h ^ index);
  }
};

// A uniform float in [0, 1) for one dimension of one sample.
constexpr float sample1D(uint64_t seed, uint32_t dimension) {
  uint64_t h = mix64(seed ^ (uint64_t(dimension) * 0xd1b54a32d192ed03ull));
  return float(h >> 40) * 0x1.0p-24f;  // 24 bits: exactly representable, never 1
}

}  // namespace ribfarm::render
