// Issue 4, "Stability on stiff and extreme cases": no method makes NaN or Inf, tau >= 0,
// transmittance in [0,1] and tending to 0 as tau grows, on the whole grid, in float and double.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/atmosphere/BoundedStepQuadrature.h"
#include "renderer/atmosphere/GaussLegendre.h"
#include "renderer/atmosphere/OpticalDepth.h"
#include "renderer/atmosphere/ThesisTrapezoid.h"
#include "renderer/atmosphere/Transmittance.h"
#include "tests/atmosphere/StabilityGrid.h"

namespace ribfarm::atmosphere {
namespace {

template <class T>
void expectSane(T tau, const char* method, double A, double B, double z0, double zd, double te) {
  SCOPED_TRACE(testing::Message() << method << " A=" << A << " B=" << B << " z0=" << z0 << " zd=" << zd
                                  << " te=" << te);
  ASSERT_TRUE(std::isfinite(tau));
  ASSERT_GE(tau, T(0));
  for (const auto& factors : {kCieloChannelFactors, kTrapecioChannelFactors})
    for (T t : transmittance(tau, factors)) {
      ASSERT_TRUE(std::isfinite(t));
      ASSERT_GE(t, T(0));
      ASSERT_LE(t, T(1));
    }
}

template <class T>
void checkGrid() {
  int points = 0;
  grid::forEachGridPoint([&](double A, double B, double z0, double zd, double te) {
    ExponentialDensity<T> air{T(A), T(B)};
    AltitudeRay<T> ray{T(z0), T(zd), T(te)};
    expectSane(thesisAnalyticTau(air, ray), "thesisAnalytic", A, B, z0, zd, te);
    expectSane(exactTau(air, ray), "exact", A, B, z0, zd, te);
    for (int n : {4, 16, 64}) expectSane(gaussLegendreTau(air, ray, n), "gaussLegendre", A, B, z0, zd, te);
    expectSane(boundedStepTau(air, ray, T(1e-5)).value, "boundedStep", A, B, z0, zd, te);

    TrapezoidSettings<T> s;
    auto march = thesisTrapezoid(air, ray.z0, ray.zd, trapezoidEnd(ray.te, s), s, T(0.5),
                                 [](T) { return Rgb<T>{1, 1, 1}; }, TrapezoidOutput::VolumeAndTau);
    expectSane(march.tau, "thesisTrapezoid", A, B, z0, zd, te);
    for (size_t c = 0; c < 3; ++c) {
      ASSERT_TRUE(std::isfinite(march.volume.color[c]));
      ASSERT_GE(march.volume.color[c], T(0));
      ASSERT_GE(march.volume.opacity[c], T(0));
      ASSERT_LE(march.volume.opacity[c], T(1));
    }
    Rgb<T> Ci{T(0.2), T(0.2), T(0.2)}, Oi{1, 1, 1};
    compositeOver(Ci, Oi, march.volume, T(kTrapecioEmissionScale));
    compositeOver(Ci, Oi, cieloVolume(exactTau(air, ray), Rgb<T>{1, 1, 1}), T(1));
    for (size_t c = 0; c < 3; ++c) {
      ASSERT_TRUE(std::isfinite(Ci[c]));
      ASSERT_TRUE(std::isfinite(Oi[c]));
    }
    ++points;
  });
  EXPECT_EQ(points, 2 * 5 * 5 * 9 * 4);
}

TEST(Stability, EveryMethodOnTheGridFloat) { checkGrid<float>(); }
TEST(Stability, EveryMethodOnTheGridDouble) { checkGrid<double>(); }

TEST(Stability, TransmittanceFallsToZeroAsTauGrows) {
  float previous = 1;
  for (float tau = 0; tau < 200; tau += 0.5f) {
    float t = transmittance(tau, kTrapecioChannelFactors)[0];
    EXPECT_LE(t, previous);
    previous = t;
  }
  EXPECT_EQ(previous, 0.f);
  EXPECT_EQ(transmittance(saturatedTau<float>(), kCieloChannelFactors), (Rgb<float>{0, 0, 0}));
  EXPECT_EQ(transmittance(saturatedTau<double>(), kCieloChannelFactors), (Rgb<double>{0, 0, 0}));
  EXPECT_EQ(transmittance(0.f, kCieloChannelFactors), (Rgb<float>{1, 1, 1}));
}

TEST(Stability, FarBelowTheGroundSaturatesInsteadOfOverflowing) {
  // exp(4e4 * 2) overflows every type; the optical depth saturates and the air is opaque.
  ExponentialDensity<double> air{60, 4e4};
  EXPECT_EQ(exactTau(air, {-2, 1, 3}), saturatedTau<double>());
  EXPECT_EQ(exactTau(ExponentialDensity<float>{60, 400}, {-0.23f, 0, 3}), saturatedTau<float>());
  EXPECT_EQ(thesisAnalyticTau(ExponentialDensity<float>{60, 0}, {0, 1, 3}), saturatedTau<float>());  // B = 0
  EXPECT_EQ(exactTau(air, {std::nan(""), 1, 3}), saturatedTau<double>());
  EXPECT_EQ(exactTau(air, {INFINITY, 1, 3}), 0);  // infinitely high: no air
}

}  // namespace
}  // namespace ribfarm::atmosphere
