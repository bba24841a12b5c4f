#pragma once
// The thesis atmosphere: density falling exponentially with altitude z in shader space,
// sigma(z) = A * exp(-B * z) (A = `densidad`, B = `decremento`, the stiffness), sampled along
// a ray whose altitude is z(t) = z0 + zd * t for t in [0, te] (zd: z-component of the unit
// direction).
//
// Usage: ExponentialDensity<float> air{60, 400};  AltitudeRay<float> ray{z0, zd, 3.0f};
//        then exactTau(air, ray), thesisAnalyticTau(air, ray), ... (OpticalDepth.h,
//        Quadrature.h), transmittance (Transmittance.h).
#include <cmath>
#include <limits>

namespace ribfarm::atmosphere {

template <class T>
struct ExponentialDensity {
  T A = 60;   // densidad: the density at z = 0
  T B = 400;  // decremento: 1 / scale height

  T at(T z) const { return A * std::exp(-B * z); }
};

template <class T>
struct AltitudeRay {
  T z0 = 0;  // altitude of the start point
  T zd = 0;  // z-component of the unit direction
  T te = 0;  // length of the integrated segment

  T altitude(T t) const { return z0 + zd * t; }
};

// The optical depth every method returns instead of overflowing: large enough that
// exp(-tau) is 0 in T, small enough that tau times the channel factors (21) and the trapezoid
// products stay finite. Methods also return it for NaN arithmetic (never NaN or Inf out).
template <class T>
T saturatedTau() {
  return std::sqrt(std::numeric_limits<T>::max());
}

template <class T>
T saturate(T tau) {
  return tau <= saturatedTau<T>() ? tau : saturatedTau<T>();  // NaN and Inf -> the cap
}

}  // namespace ribfarm::atmosphere
