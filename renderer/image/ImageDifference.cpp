#include "renderer/image/ImageDifference.h"

#include <algorithm>
#include <cmath>

namespace ribfarm::image {

double peakSignalToNoise(const RenderedImage& a, const RenderedImage& b) {
  if (a.rgba.size() != b.rgba.size() || a.rgba.empty()) return 0;
  double squares = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    double d = double(std::clamp(a.rgba[i], 0.f, 1.f)) - double(std::clamp(b.rgba[i], 0.f, 1.f));
    squares += d * d;
  }
  return squares == 0 ? INFINITY : 10 * std::log10(double(a.rgba.size()) / squares);
}

double colourRootMeanSquareError(const RenderedImage& a, const RenderedImage& b) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < std::min(a.rgba.size(), b.rgba.size()); ++i) {
    if (i % 4 == 3) continue;
    const double d = double(a.rgba[i]) - double(b.rgba[i]);
    sum += d * d;
    ++n;
  }
  return n ? std::sqrt(sum / double(n)) : 0;
}

double colourMaxDifference(const RenderedImage& a, const RenderedImage& b) {
  double most = 0;
  for (size_t i = 0; i < std::min(a.rgba.size(), b.rgba.size()); ++i)
    if (i % 4 != 3) most = std::max(most, std::fabs(double(a.rgba[i]) - double(b.rgba[i])));
  return most;
}

}  // namespace ribfarm::image
