#pragma once
// One-pass parsing of ASCII RIB numbers. Most numbers in real files have few digits
// ("0.707107", "12"), and for those the exact answer is one IEEE operation on exact operands
// (Clinger's fast path); the rest go to std::from_chars. Either way the result is the
// correctly rounded float.
#include <cstdint>

namespace ribfarm::rib {

struct NumberText {
  uint64_t mantissa = 0;  // the digits without the point
  int exponent = 0;       // value = mantissa * 10^exponent
  bool negative = false;
  bool integer = true;    // no '.' and no exponent
  bool simple = false;    // well formed and mantissa held exactly (at most 19 digits)
};

// Scans a number token in [p, end). Returns where the well-formed number stops (p itself
// when there is no digit).
[[gnu::always_inline]] inline const char* scanNumberText(const char* p, const char* end, NumberText& n) {
  const char* start = p;
  if (p < end && (*p == '-' || *p == '+')) n.negative = *p++ == '-';
  uint64_t m = 0;
  const char* digits = p;
  while (p < end && unsigned(*p - '0') < 10) m = m * 10 + unsigned(*p++ - '0');
  ptrdiff_t count = p - digits;
  if (p < end && *p == '.') {
    n.integer = false;
    const char* frac = ++p;
    while (p < end && unsigned(*p - '0') < 10) m = m * 10 + unsigned(*p++ - '0');
    n.exponent = -int(p - frac);
    count += p - frac;
  }
  if (count == 0) return start;
  if (p < end && (*p == 'e' || *p == 'E')) {
    const char* q = p + 1;
    bool expNegative = false;
    if (q < end && (*q == '-' || *q == '+')) expNegative = *q++ == '-';
    if (q < end && unsigned(*q - '0') < 10) {
      int e = 0;
      while (q < end && unsigned(*q - '0') < 10) {
        if (e < 100000) e = e * 10 + (*q - '0');
        ++q;
      }
      n.exponent += expNegative ? -e : e;
      n.integer = false;
      p = q;
    }
  }
  n.mantissa = m;
  n.simple = count <= 19;  // more digits may have overflowed the mantissa
  return p;
}

// The float for a simple number when Clinger's fast path applies.
inline bool fastFloat(const NumberText& n, float& out) {
  static constexpr float kPow10[] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
  if (!n.simple || n.mantissa > (uint64_t(1) << 24) || n.exponent < -10 || n.exponent > 10) return false;
  float v = float(n.mantissa);
  v = n.exponent < 0 ? v / kPow10[-n.exponent] : v * kPow10[n.exponent];
  out = n.negative ? -v : v;
  return true;
}

// The integer for a simple integer token that fits 32 bits.
inline bool fastInt(const NumberText& n, int32_t& out) {
  if (!n.simple || !n.integer || n.mantissa > (n.negative ? uint64_t(1) << 31 : (uint64_t(1) << 31) - 1)) return false;
  out = n.negative ? int32_t(-int64_t(n.mantissa)) : int32_t(n.mantissa);
  return true;
}

}  // namespace ribfarm::rib
