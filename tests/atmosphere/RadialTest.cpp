// The radial (global) atmosphere: grazing rays at zenith angles 85 to 91 degrees, rays through
// the periapsis and through the centre, against two long-double references.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "renderer/atmosphere/RadialAtmosphere.h"
#include "renderer/atmosphere/Reference.h"

namespace ribfarm::atmosphere {
namespace {

constexpr double kPi = 3.14159265358979323846;

// x rounded to T. The volatile store is needed: GCC 12 at -O3 kept the unrounded double in
// this test's float ray (a float member printed 0x1.00068db8bac71p+0), so the float check
// compared float results against double inputs.
template <class T>
T rounded(double x) {
  volatile T v = T(x);
  return v;
}

// An observer at altitude h above the ground R = 1, looking at zenith angle `degrees`.
template <class T>
RadialRay<T> grazingRay(double h, double degrees, double te) {
  double a = degrees * kPi / 180;
  return {{T(0), T(0), rounded<T>(1 + h)}, {rounded<T>(std::sin(a)), T(0), rounded<T>(std::cos(a))}, rounded<T>(te)};
}

template <class T>
RadialRay<Real> widen(const RadialRay<T>& r) {
  return {{r.origin[0], r.origin[1], r.origin[2]}, {r.direction[0], r.direction[1], r.direction[2]}, r.te};
}

TEST(Radial, ReferencesAgree) {
  for (double B : {4.0, 400.0, 4e4})
    for (double degrees : {85.0, 90.0, 91.0})
      for (double te : {0.05, 2.5}) {
        auto ray = widen(grazingRay<double>(1e-3, degrees, te));
        RadialDensity<Real> air{60, B, 1};
        Real a = radialReferenceTau(air, ray, ReferenceRule::TanhSinh);
        Real b = radialReferenceTau(air, ray, ReferenceRule::Romberg);
        EXPECT_GT(a, 0);
        EXPECT_LE(std::fabs(a / b - 1), 1e-12L) << B << " " << degrees << " " << te;
      }
}

TEST(Radial, ChapmanMatchesTheReferenceOnGrazingRays) {
  int checked = 0;
  for (double B : {1e-9, 4.0, 400.0, 4e4})
    for (double h : {0.0, 1e-4, 1e-2})
      for (double degrees = 85; degrees <= 91.001; degrees += 0.5)
        for (double te : {0.05, 2.5}) {  // 2.5 runs through the periapsis and out for > 90 degrees
          auto ray = grazingRay<double>(h, degrees, te);
          RadialDensity<double> air{60, B, 1};
          double tau = radialChapmanTau(air, ray);
          Real ref = radialReferenceTau(RadialDensity<Real>{60, B, 1}, widen(ray), ReferenceRule::TanhSinh);
          ASSERT_TRUE(std::isfinite(tau));
          ASSERT_GE(tau, 0);
          // The inputs themselves carry rounding: a 1-ulp change of the origin moves tau by
          // about B r ulps, so the tolerance grows with B (the problem's condition number).
          double allowed = 1e-13 + 8 * std::numeric_limits<double>::epsilon() * B * 3.5;
          EXPECT_LE(std::fabs(tau / double(ref) - 1), allowed) << B << " " << h << " " << degrees << " " << te;
          // float: the reference takes the very values the float ray holds.
          RadialRay<float> rayF = grazingRay<float>(h, degrees, te);
          float tauF = radialChapmanTau(RadialDensity<float>{60, float(B), 1}, rayF);
          Real refF = radialReferenceTau(RadialDensity<Real>{60, float(B), 1}, widen(rayF), ReferenceRule::TanhSinh);
          EXPECT_LE(std::fabs(Real(tauF) - refF), std::max(1.5e-7L * refF, Real(std::numeric_limits<float>::min())))
              << B << " " << h << " " << degrees << " " << te;
          ++checked;
        }
  EXPECT_EQ(checked, 4 * 3 * 13 * 2);
}

TEST(Radial, StableOnExtremeRays) {
  // Origins from the centre to far out, every direction class, the B grid, A = 0, long rays.
  int checked = 0;
  for (double A : {0.0, 60.0})
    for (double B : {0.0, 1e-9, 4.0, 400.0, 4e4})
      for (double r : {0.0, 0.5, 1.0, 1.001, 1e3})
        for (double degrees : {0.0, 85.0, 90.0, 91.0, 180.0})
          for (double te : {0.0, 2.5, 1e6}) {
            double a = degrees * kPi / 180;
            RadialRay<double> ray{{0, 0, r}, {std::sin(a), 0, std::cos(a)}, te};
            for (double tau : {radialChapmanTau(RadialDensity<double>{A, B, 1}, ray),
                               radialGaussLegendreTau(RadialDensity<double>{A, B, 1}, ray, 16)}) {
              ASSERT_TRUE(std::isfinite(tau)) << A << " " << B << " " << r << " " << degrees << " " << te;
              ASSERT_GE(tau, 0);
            }
            float tauF = radialChapmanTau(RadialDensity<float>{float(A), float(B), 1},
                                          grazingRay<float>(r - 1, degrees, te));
            ASSERT_TRUE(std::isfinite(tauF));
            ASSERT_GE(tauF, 0);
            ++checked;
          }
  EXPECT_EQ(checked, 2 * 5 * 5 * 5 * 3);
}

TEST(Radial, ThroughTheCentreAndDegenerateRays) {
  RadialDensity<double> air{60, 4, 1};
  RadialRay<double> through{{0, 0, 2}, {0, 0, -1}, 4};  // from r = 2 through the centre to r = 2
  double ref = double(radialReferenceTau(RadialDensity<Real>{60, 4, 1}, widen(through), ReferenceRule::Romberg));
  // Exactly 2 * integral_0^2 60 exp(-4 (r - 1)) dr.
  double closed = 2 * 60 * std::exp(4.0) * (1 - std::exp(-8.0)) / 4;
  EXPECT_NEAR(ref / closed, 1, 1e-13);
  EXPECT_NEAR(radialChapmanTau(air, through) / closed, 1, 1e-13);
  EXPECT_DOUBLE_EQ(radialChapmanTau(air, {{0, 0, 1}, {0, 0, 0}, 2}), 120);  // no direction: r stays 1
  EXPECT_EQ(radialChapmanTau(air, {{0, 0, 1}, {1, 0, 0}, 0}), 0);
  EXPECT_EQ(radialChapmanTau(RadialDensity<double>{60, 0, 1}, {{0, 0, 1}, {1, 0, 0}, 3}), 180);
  // Deep below the ground with a stiff atmosphere: saturated, not Inf.
  EXPECT_EQ(radialChapmanTau(RadialDensity<double>{60, 4e4, 1}, {{0, 0, 0.5}, {1, 0, 0}, 1}), saturatedTau<double>());
}

TEST(Radial, GaussLegendreNeedsManyPointsOnGrazingRays) {
  auto ray = grazingRay<double>(1e-3, 90.5, 2.5);
  RadialDensity<double> air{60, 400, 1};
  double ref = double(radialReferenceTau(RadialDensity<Real>{60, 400, 1}, widen(ray), ReferenceRule::TanhSinh));
  EXPECT_GT(std::fabs(radialGaussLegendreTau(air, ray, 8) / ref - 1), 1e-2);
  EXPECT_LT(std::fabs(radialChapmanTau(air, ray) / ref - 1), 1e-12);
}

}  // namespace
}  // namespace ribfarm::atmosphere
