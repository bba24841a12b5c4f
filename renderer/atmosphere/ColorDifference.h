#pragma once
// Image-difference metrics for the sky accuracy report: CIEDE2000 (Sharma, Wu, Dalal 2005)
// on tone-mapped sRGB, and linear-RGB RMSE.
//
// Usage: Lab a = displayLab({r, g, b}, exposure);   double dE = ciede2000(a, b);
//        ImageDifference d = compareImages(reference, test, pixels, exposure); // d.meanDeltaE ...
// Images are linear RGB floats, 3 per pixel, in the same pixel order.
#include <array>
#include <cstddef>

namespace ribfarm::atmosphere {

struct Lab {
  double L = 0, a = 0, b = 0;
};

// CIEDE2000 colour difference with the parametric factors kL = kC = kH = 1.
double ciede2000(const Lab& x, const Lab& y);

// The tone map of the report: scale by exposure, clamp to [0,1] (what a display shows of a
// linear image before its sRGB encoding; decoding for Lab undoes the encoding).
std::array<double, 3> toneMap(const std::array<double, 3>& linear, double exposure);
// Linear sRGB (D65) to CIELAB (D65 white).
Lab linearSrgbToLab(const std::array<double, 3>& rgb);
inline Lab displayLab(const std::array<double, 3>& linear, double exposure) {
  return linearSrgbToLab(toneMap(linear, exposure));
}
// The sRGB transfer function (linear [0,1] to encoded [0,1]) and its inverse.
double srgbEncode(double linear);
double srgbDecode(double encoded);

struct ImageDifference {
  double rmseLinear = 0;  // over all channels
  double meanDeltaE = 0, p99DeltaE = 0, maxDeltaE = 0;
};
ImageDifference compareImages(const float* reference, const float* test, size_t pixels, double exposure);

}  // namespace ribfarm::atmosphere
