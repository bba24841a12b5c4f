#pragma once
// Binary RIB stores multi-byte values big-endian (RISpec 3.2 appendix C).
#include <bit>
#include <cstdint>

namespace ribfarm::rib {

inline uint64_t readBigEndian(const unsigned char* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

inline float floatFromBigEndian(const unsigned char* p) { return std::bit_cast<float>(uint32_t(readBigEndian(p, 4))); }

}  // namespace ribfarm::rib
