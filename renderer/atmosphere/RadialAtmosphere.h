#pragma once
// The thesis "global" atmosphere: density falling with the distance r from the planet centre,
// sigma(r) = A exp(-B (r - R)), along r(t) = |o + t d|. R = 0 is the thesis form A exp(-B r);
// a reference radius (the ground) keeps A the ground density and exp(-B r) from underflowing.
//
// Usage: RadialDensity<double> air{A, B, R};  RadialRay<double> ray{{ox, oy, oz}, {dx, dy, dz}, te};
//        double tau = radialChapmanTau(air, ray);          // accurate (relative ~1e-13)
//        double tau16 = radialGaussLegendreTau(air, ray, 16);
//
// radialChapmanTau (a Chapman-function evaluation): with p the periapsis (closest point of the
// ray's line to the centre, radius rp) and s the distance along the ray from it,
// r = sqrt(rp^2 + s^2). The segment is split at p; on each piece r is monotone and
// substituting r = r_a + y^2 / B turns the piece into
//   exp(-B (r_a - R)) * integral_0^Y exp(-y^2) phi(y) dy,
//   phi(y) = 2 r y / (sqrt(B) sqrt(B delta + y^2) sqrt(r + rp)),  delta = r_a - rp = s_a^2/(r_a+rp),
// which is smooth even for rays grazing the periapsis (the 1/sqrt(r - rp) singularity of the
// r-substitution is gone), has no stiffness left (exp(-y^2) whatever B is) and factors the
// densest point out first, so nothing overflows or cancels. phi is integrated by adaptive
// Gauss-Kronrod, seeded at y = sqrt(B delta) where phi bends; y beyond 7 is dropped
// (exp(-49) = 5e-22 relative). float is evaluated in double and rounded once.
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include "renderer/atmosphere/AdaptiveQuadrature.h"
#include "renderer/atmosphere/ExponentialDensity.h"
#include "renderer/atmosphere/GaussLegendre.h"

namespace ribfarm::atmosphere {

template <class T>
struct RadialDensity {
  T A = 1;
  T B = 1;
  T R = 0;  // reference radius: sigma(R) = A

  T at(T r) const { return A * std::exp(-B * (r - R)); }
};

template <class T>
struct RadialRay {
  std::array<T, 3> origin{};     // from the planet centre
  std::array<T, 3> direction{};  // normalised here; zero means a point (r constant)
  T te = 0;
};

namespace detail {

template <class T>
T dot3(const std::array<T, 3>& a, const std::array<T, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The ray in periapsis form: r(s) = sqrt(rp^2 + s^2), s from s0 to s0 + te.
template <class T>
struct PeriapsisForm {
  T rp, s0, te;
  T radius(T s) const { return std::hypot(rp, s); }
};

template <class T>
PeriapsisForm<T> periapsisForm(const RadialRay<T>& ray) {
  const auto& o = ray.origin;
  T len = std::sqrt(dot3(ray.direction, ray.direction));
  std::array<T, 3> d = ray.direction;
  if (len > 0)
    for (auto& c : d) c /= len;
  std::array<T, 3> c = {o[1] * d[2] - o[2] * d[1], o[2] * d[0] - o[0] * d[2], o[0] * d[1] - o[1] * d[0]};
  // |o x d| is the periapsis radius without the cancellation of sqrt(|o|^2 - (o.d)^2).
  if (!(len > 0)) return {std::sqrt(dot3(o, o)), 0, 0};  // no direction: a point at |o|
  return {std::sqrt(dot3(c, c)), dot3(o, d), ray.te};
}

// integral over s in [sa, sb], 0 <= sa < sb, of exp(-B (r(s) - R)) (the density without A).
template <class T>
T chapmanPiece(const PeriapsisForm<T>& p, T B, T R, T sa, T sb, T relTol) {
  T ra = p.radius(sa), rb = p.radius(sb);
  T delta = ra + p.rp > 0 ? sa * sa / (ra + p.rp) : T(0);  // 0 / 0 for a ray through the centre
  T Y = std::sqrt(B * (sb - sa) * (sb + sa) / (ra + rb));
  T rootB = std::sqrt(B);
  auto phi = [&](T y) {
    T r = ra + y * y / B;
    return std::exp(-y * y) * 2 * r * y / (rootB * std::sqrt(B * delta + y * y) * std::sqrt(r + p.rp));
  };
  T top = std::min(Y, T(7));
  T bend = std::sqrt(B * delta);
  std::array<T, 4> breaks = {0, std::min(bend, top), std::min(T(1), top), top};
  std::sort(breaks.begin(), breaks.end());
  auto q = adaptiveGaussKronrod<T>(phi, breaks, relTol, T(0), 400);
  return std::exp(-B * (ra - R)) * q.value;
}

}  // namespace detail

// relTol is the Gauss-Kronrod target on each piece (its estimate is pessimistic: the result
// is usually far better); the float overload asks only what float can hold.
template <class T>
T radialChapmanTau(const RadialDensity<T>& d, const RadialRay<T>& ray,
                   T relTol = std::is_same_v<T, float> ? T(1e-9) : T(1e-13)) {
  if constexpr (std::is_same_v<T, float>) {
    RadialRay<double> wide{{ray.origin[0], ray.origin[1], ray.origin[2]},
                           {ray.direction[0], ray.direction[1], ray.direction[2]}, ray.te};
    double tau = radialChapmanTau<double>({d.A, d.B, d.R}, wide, double(relTol));
    return saturate(float(std::fmin(tau, double(saturatedTau<float>()))));
  } else {
    auto p = detail::periapsisForm(ray);
    if (!(d.A > 0) || !(ray.te > 0)) return 0;
    if (!(p.te > 0) || d.B == 0) return saturate(d.at(p.radius(p.s0)) * ray.te);  // r constant
    // Densest point first: where r is smallest on the segment (an end, or the periapsis).
    T rmin = (p.s0 < 0 && p.s0 + p.te > 0) ? p.rp : std::min(p.radius(p.s0), p.radius(p.s0 + p.te));
    if (-d.B * (rmin - d.R) > std::log(saturatedTau<T>() / (d.A * p.te))) return saturatedTau<T>();
    T s0 = p.s0, s1 = p.s0 + p.te, sum = 0;
    if (s0 < 0) sum += detail::chapmanPiece(p, d.B, d.R, std::max(T(0), -s1), -s0, relTol);
    if (s1 > 0) sum += detail::chapmanPiece(p, d.B, d.R, std::max(T(0), s0), s1, relTol);
    return saturate(d.A * sum);
  }
}

// Single-panel Gauss-Legendre along t, for the accuracy comparison.
template <class T>
T radialGaussLegendreTau(const RadialDensity<T>& d, const RadialRay<T>& ray, int n) {
  auto p = detail::periapsisForm(ray);
  if (!(ray.te > 0)) return 0;
  return saturate(gaussLegendre([&](T t) { return d.at(p.radius(p.s0 + t)); }, T(0), ray.te, n));
}

}  // namespace ribfarm::atmosphere
