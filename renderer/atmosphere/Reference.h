#pragma once
// Reference optical depths in long double for the accuracy tests and the benchmark,
// independent of the methods under test: two different quadratures (tanh-sinh and Romberg)
// over panels laid out geometrically from the densest point of the ray, so the decay scale
// 1/B is resolved however stiff the atmosphere is. They agree with each other to about 1e-17
// where the integrand is representable; tests hold them to 1e-12.
//
// Usage: long double ref = planarReferenceTau(A, B, z0, zd, te);     // the exact form
//        long double q = planarQuadratureTau(A, B, z0, zd, te, ReferenceRule::TanhSinh);
//        long double r = radialReferenceTau(air, ray, ReferenceRule::Romberg);
#include "renderer/atmosphere/ExponentialDensity.h"
#include "renderer/atmosphere/RadialAtmosphere.h"

namespace ribfarm::atmosphere {

enum class ReferenceRule { TanhSinh, Romberg };

using Real = long double;

// The planar exponential has a closed form: exactTau in long double (11 more bits than double).
Real planarReferenceTau(Real A, Real B, Real z0, Real zd, Real te);
// The same integral by quadrature, to check that closed form independently.
Real planarQuadratureTau(Real A, Real B, Real z0, Real zd, Real te, ReferenceRule rule);
// The radial model has no closed form: quadrature along t, split at the periapsis.
Real radialReferenceTau(const RadialDensity<Real>& d, const RadialRay<Real>& ray, ReferenceRule rule);

}  // namespace ribfarm::atmosphere
