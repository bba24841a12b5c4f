#pragma once
// The error-controlled quadrature of the exponential atmosphere: composite Gauss-Legendre
// whose panel width is derived from the integrand's derivative bound, so the requested
// relative tolerance is guaranteed (up to rounding), not estimated.
//
// Usage: auto q = boundedStepTau(air, ray, 1e-6);   // q.value, q.evaluations, q.errorBound
//
// Why it is guaranteed: along the ray sigma(t) = A exp(-B z0) exp(-lambda t) with
// lambda = B zd, so |sigma^(2m)| = |lambda|^2m sigma. The m-point Gauss-Legendre error on a
// panel of width h is h^(2m+1) (m!)^4 / ((2m+1) ((2m)!)^3) sigma^(2m)(xi), and the panel's
// integral is at least h * min sigma, with max/min sigma = exp(|lambda| h) there. So the
// relative error of every panel is at most c_m x^2m e^x with x = |lambda| h; the width is the
// x that makes this tol/2. Panels start at the densest end, and the march stops once the
// integral of everything left, at most sigma(s)/|lambda|, is below tol/2 of the sum: the
// total relative error is at most tol. Rounding adds a few ulps per evaluation on top (in
// float, ask for no less than about 1e-6).
#include <algorithm>
#include <cmath>

#include "renderer/atmosphere/ExponentialDensity.h"
#include "renderer/atmosphere/GaussLegendre.h"

namespace ribfarm::atmosphere {

inline constexpr int kBoundedStepPoints = 8;  // m: points per panel

template <class T>
struct BoundedStepResult {
  T value = 0;
  T errorBound = 0;  // relative, truncation only: at most the requested tolerance
  int evaluations = 0;
};

// x = |lambda| h with c_m x^2m e^x = tolerance / 2 (Newton on the logarithm).
double boundedStepPanelScale(double tolerance);

template <class T>
BoundedStepResult<T> boundedStepTau(const ExponentialDensity<T>& d, const AltitudeRay<T>& r, T tolerance) {
  BoundedStepResult<T> q;
  if (!(r.te > 0) || !(d.A > 0)) return q;
  T lambda = std::fabs(d.B * r.zd);
  T width = lambda > 0 ? std::min(r.te, T(boundedStepPanelScale(double(tolerance)) / double(lambda))) : r.te;
  bool fromStart = d.B * r.zd >= 0;  // the densest end is t = 0
  auto sigmaAt = [&](T s) {  // s: distance from the densest end
    ++q.evaluations;
    return d.at(r.altitude(fromStart ? s : r.te - s));
  };
  T s = 0;
  while (s < r.te) {
    T next = std::min(r.te, s + width);
    if (!(next > s)) break;
    q.value += gaussLegendre(sigmaAt, s, next, kBoundedStepPoints);
    s = next;
    if (s >= r.te || lambda == 0 || !std::isfinite(q.value)) break;
    T tail = sigmaAt(s) / lambda;
    if (tail <= q.value * tolerance / 2) {
      q.errorBound = q.value > 0 ? tail / q.value : 0;  // both underflowed: 0 is exact
      break;
    }
  }
  q.errorBound += tolerance / 2;
  q.value = saturate(q.value);
  return q;
}

}  // namespace ribfarm::atmosphere
