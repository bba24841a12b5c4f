#include "renderer/atmosphere/Reference.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "renderer/atmosphere/OpticalDepth.h"

namespace ribfarm::atmosphere {
namespace {

using Integrand = std::function<Real(Real)>;

constexpr Real kPi = 3.141592653589793238462643383279502884L;
// A panel is done when two levels agree to kRelative of its value (ten long-double ulps) or to
// kAbsolute times the densest panel's width (the integrand is at most 1 there, so this is
// negligible against the whole integral).
constexpr Real kRelative = 1e-18L;
constexpr Real kAbsolute = 1e-21L;

bool converged(Real previous, Real next, Real absTol) {
  return std::fabs(next - previous) <= std::max(absTol, kRelative * std::fabs(next));
}

// Double-exponential (tanh-sinh) rule, halving the step until two levels agree.
Real tanhSinh(const Integrand& f, Real a, Real b, Real absTol) {
  Real half = (b - a) / 2, mid = a + half;
  auto term = [&](Real u) {
    Real s = kPi / 2 * std::sinh(u);
    Real c = std::cosh(s);
    Real w = kPi / 2 * std::cosh(u) / (c * c);
    Real x = std::tanh(s);
    return w * (f(mid - half * x) + f(mid + half * x));
  };
  const Real uMax = 3.25L;  // weights below 1e-32 beyond
  Real h = 0.5L, sum = f(mid) * kPi / 2;
  for (Real u = h; u <= uMax; u += h) sum += term(u);
  Real estimate = sum * h;
  for (int level = 0; level < 12; ++level) {
    h /= 2;
    for (Real u = h; u <= uMax; u += 2 * h) sum += term(u);
    Real next = sum * h;
    bool done = level >= 2 && converged(estimate * half, next * half, absTol);
    estimate = next;
    if (done) break;
  }
  return estimate * half;
}

// Romberg: trapezoid sums at halving steps with Richardson extrapolation.
Real romberg(const Integrand& f, Real a, Real b, Real absTol) {
  constexpr int kLevels = 20;
  std::vector<Real> previous(kLevels), current(kLevels);
  Real h = b - a, trapezoid = h * (f(a) + f(b)) / 2;
  previous[0] = trapezoid;
  for (int level = 1; level < kLevels; ++level) {
    h /= 2;
    Real add = 0;
    long points = 1L << (level - 1);
    for (long i = 0; i < points; ++i) add += f(a + (2 * i + 1) * h);
    current[0] = previous[0] / 2 + h * add;
    Real factor = 1;
    for (int k = 1; k <= level; ++k) {
      factor *= 4;
      current[size_t(k)] = current[size_t(k - 1)] + (current[size_t(k - 1)] - previous[size_t(k - 1)]) / (factor - 1);
    }
    if (level >= 3 && converged(previous[size_t(level - 1)], current[size_t(level)], absTol))
      return current[size_t(level)];
    std::swap(previous, current);
  }
  return previous[kLevels - 1];
}

// Panels doubling in width away from the densest point, from 1/(16 rate) on.
Real integratePanels(const Integrand& f, Real a, Real b, Real dense, Real rate, ReferenceRule rule) {
  std::vector<Real> edges = {a, b, dense};
  Real first = rate > 0 ? 1 / (16 * rate) : b - a;
  for (Real d = first; d < b - a; d *= 2) {
    if (dense - d > a) edges.push_back(dense - d);
    if (dense + d < b) edges.push_back(dense + d);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  Real absTol = kAbsolute * std::min(first, b - a);
  Real sum = 0;
  for (size_t i = 0; i + 1 < edges.size(); ++i)
    sum += rule == ReferenceRule::TanhSinh ? tanhSinh(f, edges[i], edges[i + 1], absTol)
                                           : romberg(f, edges[i], edges[i + 1], absTol);
  return sum;
}

}  // namespace

Real planarReferenceTau(Real A, Real B, Real z0, Real zd, Real te) {
  return exactTau<Real>({A, B}, {z0, zd, te});
}

Real planarQuadratureTau(Real A, Real B, Real z0, Real zd, Real te, ReferenceRule rule) {
  if (!(A > 0) || !(te > 0)) return 0;
  Real dense = B * zd >= 0 ? 0 : te;  // where sigma is largest
  Real zDense = z0 + zd * dense;
  // sigma(t) / sigma(dense) = exp(-B zd (t - dense)), with no cancellation in the altitude.
  Integrand shape = [&](Real t) { return std::exp(-B * zd * (t - dense)); };
  return A * std::exp(-B * zDense) * integratePanels(shape, 0, te, dense, std::fabs(B * zd), rule);
}

Real radialReferenceTau(const RadialDensity<Real>& d, const RadialRay<Real>& ray, ReferenceRule rule) {
  if (!(d.A > 0) || !(ray.te > 0)) return 0;
  auto p = detail::periapsisForm(ray);
  if (!(p.te > 0)) return d.at(p.radius(p.s0)) * ray.te;
  Real dense = std::clamp(-p.s0, Real(0), p.te);  // t of the periapsis, or the nearer end
  Real sDense = p.s0 + dense, rMin = p.radius(sDense);
  // r(s) - r_min = (s - s*)(s + s*) / (r(s) + r_min): no cancellation near the densest point.
  Integrand shape = [&](Real t) {
    Real s = p.s0 + t, r = p.radius(s);
    if (r + rMin == 0) return Real(1);  // at the centre itself, on a ray through it
    return std::exp(-d.B * ((s - sDense) * (s + sDense) / (r + rMin)));
  };
  return d.A * std::exp(-d.B * (rMin - d.R)) * integratePanels(shape, 0, p.te, dense, std::fabs(d.B), rule);
}

}  // namespace ribfarm::atmosphere
