#pragma once
// What the one-point noise (Noise.cpp) and the many-point kernel (NoiseLanes.cpp) share, so
// the two give the same bits: the hash streams, the lattice and the bound of the raw noise.
#include <array>
#include <cmath>
#include <cstdint>

namespace ribfarm::sl::lattice {

// Independent streams: the float result, the three components of a vector result, cells.
inline constexpr uint64_t kFloatSalt = 0x5851f42d4c957f2dull;
inline constexpr std::array<uint64_t, 3> kComponentSalts = {
    0x14057b7ef767814full, 0x2545f4914f6cdd1dull, 0x9e3779b97f4a7c15ull};
inline constexpr uint64_t kCellSalt = 0xda942042e4dd58b5ull;
// Odd multipliers that spread each lattice axis over the whole 64-bit word before mixing.
inline constexpr std::array<uint64_t, 4> kAxisMultipliers = {
    0xd1b54a32d192ed03ull, 0xaef17502108ef2d9ull, 0xbf58476d1ce4e5b9ull, 0x94d049bb133111ebull};
inline constexpr float kLatticeWrap = 1073741824.f;  // 2^30

inline float latticeCoordinate(float x) {
  if (!std::isfinite(x)) return 0;
  return std::fabs(x) < kLatticeWrap ? x : std::fmod(x, kLatticeWrap);
}

inline float fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }

template <int N>
inline constexpr float kGradientLength = N == 1 ? 1.f : N == 2 ? 1.f : N == 3 ? 1.41421356f : 1.73205081f;

// |raw noise| <= |g|max * sqrt(N) / 2 (Jensen on the fade weights); see Noise.h.
template <int N>
float noiseBound() {
  return kGradientLength<N> * std::sqrt(float(N)) * 0.5f;
}

}  // namespace ribfarm::sl::lattice
