#include "renderer/atmosphere/ColorDifference.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace ribfarm::atmosphere {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180; }
double degrees(double radians) { return radians * 180 / std::numbers::pi; }

// Hue angle in degrees, [0, 360); 0 for a neutral colour.
double hue(double b, double aPrime) {
  if (b == 0 && aPrime == 0) return 0;
  double h = degrees(std::atan2(b, aPrime));
  return h < 0 ? h + 360 : h;
}

}  // namespace

double ciede2000(const Lab& x, const Lab& y) {
  double c1 = std::hypot(x.a, x.b), c2 = std::hypot(y.a, y.b);
  double cMean7 = std::pow((c1 + c2) / 2, 7);
  double g = 0.5 * (1 - std::sqrt(cMean7 / (cMean7 + std::pow(25.0, 7))));
  double a1 = (1 + g) * x.a, a2 = (1 + g) * y.a;
  double c1p = std::hypot(a1, x.b), c2p = std::hypot(a2, y.b);
  double h1 = hue(x.b, a1), h2 = hue(y.b, a2);

  double dL = y.L - x.L, dC = c2p - c1p;
  double dh = 0;
  if (c1p * c2p != 0) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    else if (dh < -180) dh += 360;
  }
  double dH = 2 * std::sqrt(c1p * c2p) * std::sin(radians(dh / 2));

  double lMean = (x.L + y.L) / 2, cMeanP = (c1p + c2p) / 2;
  double hMean = h1 + h2;
  if (c1p * c2p != 0) {
    if (std::fabs(h1 - h2) <= 180) hMean /= 2;
    else hMean = hMean < 360 ? (hMean + 360) / 2 : (hMean - 360) / 2;
  }
  double t = 1 - 0.17 * std::cos(radians(hMean - 30)) + 0.24 * std::cos(radians(2 * hMean)) +
             0.32 * std::cos(radians(3 * hMean + 6)) - 0.20 * std::cos(radians(4 * hMean - 63));
  double dTheta = 30 * std::exp(-std::pow((hMean - 275) / 25, 2));
  double cMeanP7 = std::pow(cMeanP, 7);
  double rC = 2 * std::sqrt(cMeanP7 / (cMeanP7 + std::pow(25.0, 7)));
  double l50 = (lMean - 50) * (lMean - 50);
  double sL = 1 + 0.015 * l50 / std::sqrt(20 + l50);
  double sC = 1 + 0.045 * cMeanP;
  double sH = 1 + 0.015 * cMeanP * t;
  double rT = -std::sin(radians(2 * dTheta)) * rC;
  double l = dL / sL, c = dC / sC, h = dH / sH;
  return std::sqrt(l * l + c * c + h * h + rT * c * h);
}

std::array<double, 3> toneMap(const std::array<double, 3>& linear, double exposure) {
  std::array<double, 3> out;
  for (size_t i = 0; i < 3; ++i) {
    double v = linear[i] * exposure;
    out[i] = std::isnan(v) ? 0 : std::clamp(v, 0.0, 1.0);
  }
  return out;
}

double srgbEncode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }
double srgbDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

Lab linearSrgbToLab(const std::array<double, 3>& rgb) {
  // sRGB primaries to XYZ (IEC 61966-2-1), relative to the D65 white.
  double X = 0.4124564 * rgb[0] + 0.3575761 * rgb[1] + 0.1804375 * rgb[2];
  double Y = 0.2126729 * rgb[0] + 0.7151522 * rgb[1] + 0.0721750 * rgb[2];
  double Z = 0.0193339 * rgb[0] + 0.1191920 * rgb[1] + 0.9503041 * rgb[2];
  auto f = [](double t) {
    constexpr double d = 6.0 / 29;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29;
  };
  double fx = f(X / 0.95047), fy = f(Y), fz = f(Z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

ImageDifference compareImages(const float* reference, const float* test, size_t pixels, double exposure) {
  ImageDifference d;
  if (pixels == 0) return d;
  std::vector<double> deltas(pixels);
  double squares = 0, sum = 0;
  for (size_t i = 0; i < pixels; ++i) {
    std::array<double, 3> r, t;
    for (size_t c = 0; c < 3; ++c) {
      r[c] = reference[3 * i + c];
      t[c] = test[3 * i + c];
      squares += (r[c] - t[c]) * (r[c] - t[c]);
    }
    deltas[i] = ciede2000(displayLab(r, exposure), displayLab(t, exposure));
    sum += deltas[i];
  }
  d.rmseLinear = std::sqrt(squares / double(3 * pixels));
  d.meanDeltaE = sum / double(pixels);
  std::sort(deltas.begin(), deltas.end());
  d.maxDeltaE = deltas.back();
  d.p99DeltaE = deltas[std::min(pixels - 1, size_t(std::ceil(0.99 * double(pixels))) - 1)];
  return d;
}

}  // namespace ribfarm::atmosphere
