#include "renderer/atmosphere/BoundedStepQuadrature.h"

#include <cmath>

namespace ribfarm::atmosphere {

double boundedStepPanelScale(double tolerance) {
  const double m = kBoundedStepPoints;
  double logC = 4 * std::lgamma(m + 1) - std::log(2 * m + 1) - 3 * std::lgamma(2 * m + 1);
  double target = std::log(std::fmax(tolerance, 1e-300) / 2) - logC;  // solve 2m ln x + x = target
  double x = 1;
  for (int i = 0; i < 60; ++i) {
    double f = 2 * m * std::log(x) + x - target;
    double next = x - f / (2 * m / x + 1);
    x = next > 0 ? next : x / 2;
    if (std::fabs(f) < 1e-12) break;
  }
  return x;
}

}  // namespace ribfarm::atmosphere
