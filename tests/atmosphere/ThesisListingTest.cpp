// The thesis listings reproduced with their quirks: the seam of `cielo` at |zd| = 1e-9 and the
// `cielo_trapecio` march, against the exact model that has no seam.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/atmosphere/OpticalDepth.h"
#include "renderer/atmosphere/ThesisTrapezoid.h"
#include "renderer/atmosphere/Transmittance.h"

namespace ribfarm::atmosphere {
namespace {

const ExponentialDensity<float> kCieloDefaults{60, 400};  // densidad, decremento
constexpr float kTe = float(kCieloRayLength);

TEST(CieloListing, JumpsAtTheHorizontalThreshold) {
  for (float z0 : {0.f, 0.01f, 0.1f}) {
    float above = std::nextafter(1e-9f, 1.f), below = 1e-9f;
    float general = thesisAnalyticTau(kCieloDefaults, {z0, above, kTe});
    float horizontal = thesisAnalyticTau(kCieloDefaults, {z0, below, kTe});
    // The horizontal branch is A te exp(-B z0); the general branch has fallen to ~0 already
    // (A te^2 zd^2 exp(-z0) / B ~ 1e-18): the jump is the whole horizontal value.
    float jumpExpected = 60 * kTe * std::exp(-400 * z0);
    EXPECT_NEAR(horizontal, jumpExpected, 1e-6f * jumpExpected) << z0;
    EXPECT_LT(general, 1e-15f) << z0;
    EXPECT_NEAR(horizontal - general, jumpExpected, 1e-6f * jumpExpected) << z0;
  }
  // At the camera (z0 = 0) the seam is 180: exp(-180) against exp(-0) in the blue channel.
  EXPECT_EQ(thesisAnalyticTau(kCieloDefaults, {0.f, 1e-9f, kTe}), 180.f);
  EXPECT_EQ(thesisAnalyticTau(kCieloDefaults, {0.f, -1e-9f, kTe}), 180.f);
  EXPECT_LT(thesisAnalyticTau(kCieloDefaults, {0.f, -2e-9f, kTe}), 1e-15f);
}

TEST(CieloListing, GeneralCaseIsNotTheIntegral) {
  // zd = 1, z0 = 0: the listing gives A te zd / B (1 - exp(-te)) * ... ; the integral is
  // A / B (1 - exp(-B te)). They differ by a factor te (1 - exp(-te)) ~ 2.85.
  float listing = thesisAnalyticTau(kCieloDefaults, {0, 1, kTe});
  float exact = exactTau(kCieloDefaults, {0, 1, kTe});
  EXPECT_NEAR(listing, 60 * 3 * (1 - std::exp(-3.f)) / 400, 1e-6f);
  EXPECT_NEAR(exact, 60.f / 400 * (1 - std::exp(-1200.f)), 1e-7f);
  EXPECT_NEAR(listing / exact, 3 * (1 - std::exp(-3.f)), 1e-5f);
}

TEST(ExactModel, ContinuousAcrossTheHorizon) {
  for (float z0 : {0.f, 0.01f, 0.1f}) {
    double level = exactTau<double>({60, 400}, {z0, 0, 3});
    for (double zd : {1e-12, -1e-12, 1e-9, -1e-9, 1e-7, -1e-7}) {
      double tau = exactTau<double>({60, 400}, {z0, zd, 3});
      // First order: tau(zd) / tau(0) = 1 - x/2 up, 1 + x/2 down, x = B |zd| te.
      EXPECT_LE(std::fabs(tau / level - 1), 400 * 3 * std::fabs(zd)) << z0 << " " << zd;
    }
    double justAbove = exactTau<double>({60, 400}, {z0, std::nextafter(1e-9, 1), 3});
    double atThreshold = exactTau<double>({60, 400}, {z0, 1e-9, 3});
    EXPECT_LE(std::fabs(justAbove / atThreshold - 1), 1e-15);
  }
}

TEST(CieloListing, VolumeAndCompositeAsPrinted) {
  // Ov = (exp(-21 tau), exp(-2.25 tau), exp(-tau)) is used as the opacity; Cv = li * Ov.
  Volume<float> v = cieloVolume(0.1f, Rgb<float>{1, 0.5f, 0.25f});
  EXPECT_FLOAT_EQ(v.opacity[0], std::exp(-2.1f));
  EXPECT_FLOAT_EQ(v.opacity[1], std::exp(-0.225f));
  EXPECT_FLOAT_EQ(v.opacity[2], std::exp(-0.1f));
  EXPECT_FLOAT_EQ(v.color[1], 0.5f * std::exp(-0.225f));
  Rgb<float> Ci{0.2f, 0.2f, 0.2f}, Oi{1, 1, 1};
  compositeOver(Ci, Oi, v, 1.f);
  EXPECT_FLOAT_EQ(Ci[2], 0.25f * std::exp(-0.1f) + (1 - std::exp(-0.1f)) * 0.2f);
  EXPECT_FLOAT_EQ(Oi[0], 1.f);
}

TEST(TrapecioListing, OneSegmentByHand) {
  // Steps pinned to te: the first (jitter 1) lands on te, one segment, then the march ends.
  ExponentialDensity<float> air{60, 4};
  TrapezoidSettings<float> s{0, 100, 0.5f, 0.5f, 50};
  auto li = [](float t) { return Rgb<float>{t, 1, 2}; };
  auto m = thesisTrapezoid(air, 0.1f, 0.6f, 0.5f, s, 1.f, li);
  float g0 = 60 * std::exp(-4 * 0.1f), g1 = 60 * std::exp(-4 * (0.1f + 0.5f * 0.6f));
  float tau = 0.25f * (g0 + g1);
  EXPECT_EQ(m.steps, 2);
  EXPECT_FLOAT_EQ(m.tau, tau);
  float dO[3] = {1 - std::exp(-tau), 1 - std::exp(-2.25f * tau), 1 - std::exp(-21 * tau)};
  float light[3] = {0.25f * (0.5f * g1 + 0 * g0), 0.25f * (g1 + g0), 0.25f * (2 * g1 + 2 * g0)};
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(m.volume.opacity[c], dO[c]);
    EXPECT_FLOAT_EQ(m.volume.color[c], light[c] * dO[c]);
  }
  Rgb<float> Ci{0.2f, 0.2f, 0.2f}, Oi{0, 0, 0};
  compositeOver(Ci, Oi, m.volume, float(kTrapecioEmissionScale));
  EXPECT_FLOAT_EQ(Ci[1], 15 * light[1] * dO[1] + (1 - dO[1]) * 0.2f);
}

TEST(TrapecioListing, ConvergesToTheIntegralWithFineSteps) {
  ExponentialDensity<double> air{60, 4};
  TrapezoidSettings<double> s{0, 100, 1e-3, 1e-3, 50};
  auto white = [](double) { return Rgb<double>{1, 1, 1}; };
  double te = trapezoidEnd(3.0, s);
  auto m = thesisTrapezoid(air, 0.0, 1.0, te, s, 1.0, white, TrapezoidOutput::VolumeAndTau);
  double exact = exactTau<double>(air, {0, 1, te});
  // Trapezoid error (h lambda)^2 / 12 relative, h = 1e-3, lambda = 4; the last step is shorter.
  EXPECT_NEAR(m.tau / exact, 1, 1e-5);
  EXPECT_NEAR(m.steps, 3000, 2);
}

TEST(TrapecioListing, JitterMovesOnlyTheFirstStepAndDomeDefaults) {
  ExponentialDensity<float> air{50, 200};
  auto s = TrapezoidSettings<float>::dome();
  EXPECT_EQ(s.end, 20);
  EXPECT_EQ(s.k, 70);
  float te = trapezoidEnd(2000.f, s);
  EXPECT_FLOAT_EQ(te, 19.9999f);
  auto white = [](float) { return Rgb<float>{1, 1, 1}; };
  auto a = thesisTrapezoid(air, 0.f, 0.2f, te, s, 0.f, white, TrapezoidOutput::VolumeAndTau);
  auto b = thesisTrapezoid(air, 0.f, 0.2f, te, s, 0.999f, white, TrapezoidOutput::VolumeAndTau);
  EXPECT_GT(a.steps, 40);
  EXPECT_NE(a.tau, b.tau);
  EXPECT_NEAR(a.tau / b.tau, 1, 0.05);
  // Nothing to march: te before the start.
  EXPECT_EQ(thesisTrapezoid(air, 0.f, 1.f, -1.f, s, 0.5f, white).steps, 0);
}

}  // namespace
}  // namespace ribfarm::atmosphere
