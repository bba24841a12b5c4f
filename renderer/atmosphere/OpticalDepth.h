#pragma once
// Closed forms of the optical depth tau = integral_0^te sigma(z0 + zd t) dt of the
// exponential atmosphere (ExponentialDensity.h): the thesis listing and the exact integral.
//
// Usage (shader `cielo` as printed, te fixed at 3.0 there):
//   float tau = thesisAnalyticTau(air, AltitudeRay<float>{z0, zd, kCieloRayLength});
// and the corrected model for any segment:
//   float tau = exactTau(air, AltitudeRay<float>{z0, zd, te});
#include <cmath>
#include <type_traits>

#include "renderer/atmosphere/ExponentialDensity.h"

namespace ribfarm::atmosphere {

// The listing of `cielo` integrates a fixed length instead of the segment to the dome.
inline constexpr double kCieloRayLength = 3.0;
// Below this |zd| the listing switches to its horizontal-ray form.
inline constexpr double kCieloHorizontalZd = 1e-9;

// Shader `cielo` of the thesis (Annex 3) exactly as printed, in T arithmetic:
//   |zd| > 1e-9:  tau = abs((A * te) * (exp(-(z0 + zd*te)) - exp(-z0)) / (B / zd))
//   otherwise:    tau = abs(A * te * exp(-(B * z0)))
// Quirks, kept on purpose so thesis scenes look as they did:
//  1. the general case has no B in its exponents (the exact integral has exp(-B z));
//  2. it multiplies by zd / B where the exact integral divides by B * zd, and by te;
//  3. so it tends to 0 as zd -> 0 (like A te^2 zd^2 exp(-z0) / B) while the horizontal case
//     is A te exp(-B z0): the result jumps at |zd| = 1e-9 (a seam at the horizon);
//  4. abs() hides the sign the wrong formula gets for rays going down;
//  5. te is a constant 3.0 in the shader (kCieloRayLength), not the distance to the dome;
//  6. B = 0 divides by zero (Inf, or NaN when both exponentials underflow).
// Overflowing, infinite or NaN results saturate (saturatedTau), so no NaN or Inf leaves.
template <class T>
T thesisAnalyticTau(const ExponentialDensity<T>& d, const AltitudeRay<T>& r) {
  T tau;
  if (std::fabs(r.zd) > T(kCieloHorizontalZd))
    tau = std::fabs((d.A * r.te) * (std::exp(-(r.z0 + r.zd * r.te)) - std::exp(-r.z0)) / (d.B / r.zd));
  else
    tau = std::fabs(d.A * r.te * std::exp(-(d.B * r.z0)));
  return saturate(tau);
}

// g(x) = (1 - exp(-x)) / x for x >= 0, without the cancellation of the naive form; g(0) = 1.
template <class T>
T expm1Ratio(T x) {
  if (x < T(1e-4)) return 1 - x / 2 * (1 - x / 3 * (1 - x / 4));  // truncation < x^4/120
  return -std::expm1(-x) / x;
}

// The exact integral, tau = A te exp(-u_min) g(|B zd| te), where u = B z(t) is linear in t and
// u_min is its smaller end value: the factor taken out is the densest end of the segment, so
// g in (0, 1] never overflows and nothing cancels (the printed derivation A/(B zd) (exp(-B z0)
// - exp(-B z1)) cancels as B zd te -> 0). u_min is carried as a double-word (fma) so that the
// rounding of B * z does not cost |B z| ulps in exp. Saturates instead of overflowing far below
// z = 0. te <= 0 or A <= 0 give 0.
//
// float is evaluated in double and rounded once: a float-only evaluation makes up to ~3 ulps
// (3.6e-7 relative), beyond the 1.5e-7 asked of it.
template <class T>
T exactTau(const ExponentialDensity<T>& d, const AltitudeRay<T>& r) {
  if constexpr (std::is_same_v<T, float>) {
    double tau = exactTau<double>({d.A, d.B}, {r.z0, r.zd, r.te});
    return saturate(float(std::fmin(tau, double(saturatedTau<float>()))));
  } else {
    if (!(d.A > 0) || !(r.te > 0)) return 0;
    T slope = d.B * r.zd;  // du/dt
    // u at the densest end, as hi + lo.
    T zhi = r.z0, zlo = 0;
    if (slope < 0) {  // density grows along the ray: the far end is densest
      T q = r.zd * r.te;
      T qlo = std::fma(r.zd, r.te, -q);
      zhi = r.z0 + q;
      T bv = zhi - r.z0;
      zlo = (r.z0 - (zhi - bv)) + (q - bv) + qlo;  // two-sum error plus the product's
    }
    T uhi = d.B * zhi;
    T ulo = std::fma(d.B, zhi, -uhi) + d.B * zlo;
    T scale = d.A * r.te * expm1Ratio(std::fabs(slope) * r.te);
    if (!std::isfinite(uhi)) return uhi > 0 ? T(0) : saturatedTau<T>();  // +Inf: no air; NaN, -Inf: cap
    T e = std::exp(-uhi);
    if (e <= std::numeric_limits<T>::max()) return saturate(scale * e * (1 - ulo));
    // exp alone overflows; the product may still fit when scale is tiny (it rarely is).
    if (-uhi > std::log(saturatedTau<T>() / scale)) return saturatedTau<T>();
    return saturate(std::exp(-uhi + std::log(scale)));
  }
}

}  // namespace ribfarm::atmosphere
