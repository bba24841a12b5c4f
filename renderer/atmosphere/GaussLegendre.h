#pragma once
// Gauss-Legendre quadrature, n = 1..64 points, and the fixed-cost optical depth it gives.
//
// Usage: T tau = gaussLegendreTau(air, ray, 16);              // n density samples per ray
//        T v = gaussLegendre([&](T t) { return f(t); }, a, b, n);
// Nodes and weights are computed once per type (Newton on the Legendre recurrence in long
// double, then rounded), so float and double rules are the correctly rounded ones.
// A single panel: exact for polynomials of degree 2n - 1, but on a stiff atmosphere (B |zd| te
// large) the density lives in a sliver of the segment the nodes do not resolve.
#include <span>

#include "renderer/atmosphere/ExponentialDensity.h"

namespace ribfarm::atmosphere {

inline constexpr int kMaxGaussLegendrePoints = 64;

template <class T>
struct QuadratureRule {
  std::span<const T> nodes;    // on [-1, 1]
  std::span<const T> weights;  // sum 2
};

// Throws std::invalid_argument for n outside [1, 64].
template <class T>
QuadratureRule<T> gaussLegendreRule(int n);

template <class T, class F>
T gaussLegendre(F&& f, T a, T b, int n) {
  QuadratureRule<T> rule = gaussLegendreRule<T>(n);
  T half = (b - a) / 2, mid = a + half, sum = 0;
  for (size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * f(mid + half * rule.nodes[i]);
  return sum * half;
}

template <class T>
T gaussLegendreTau(const ExponentialDensity<T>& d, const AltitudeRay<T>& r, int n) {
  if (!(r.te > 0)) return 0;
  return saturate(gaussLegendre([&](T t) { return d.at(r.altitude(t)); }, T(0), r.te, n));
}

}  // namespace ribfarm::atmosphere
