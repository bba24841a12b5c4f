// thesisTrapezoid leaves out work that cannot change its result; these tests hold it to a
// sample-by-sample transcription of the cielo_trapecio listing (every sample's density, light
// and transmittances, the march to te), bit for bit, on a grid of rays.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "renderer/atmosphere/ThesisTrapezoid.h"

namespace ribfarm::atmosphere {
namespace {

// The listing as printed (Annex 3), with the same saturation and end-of-march guards.
template <class T, class LightAt>
TrapezoidMarch<T> listingTrapezoid(const ExponentialDensity<T>& d, T z0, T zd, T te, const TrapezoidSettings<T>& s,
                                   T jitter, LightAt&& lightAt) {
  TrapezoidMarch<T> m;
  auto density = [&](T t) { return saturate(d.A * std::exp(-d.B * (z0 + t * zd))); };
  auto step = [&](T g) { return std::min(std::max(1 / (s.k * g + T(0.001)), s.minStep), s.maxStep); };
  T t = s.start;
  if (!(t < te)) return m;
  T dtau = density(t);
  Rgb<T> li = lightAt(t);
  T ss = jitter * std::min(step(dtau), te - t);
  t += ss;
  m.steps = 1;
  while (t <= te) {
    T ultDtau = dtau;
    Rgb<T> ultLi = li;
    dtau = density(t);
    li = lightAt(t);
    T tau = T(0.5) * ss * (dtau + ultDtau);
    m.tau += tau;
    Rgb<T> kept = transmittance(tau, kTrapecioChannelFactors);
    for (size_t c = 0; c < 3; ++c) {
      T dO = 1 - kept[c];
      T dC = T(0.5) * ss * (li[c] * dtau + ultLi[c] * ultDtau) * dO;
      m.volume.color[c] += (1 - m.volume.opacity[c]) * dC;
      m.volume.opacity[c] += (1 - m.volume.opacity[c]) * dO;
    }
    ss = std::max(std::min(step(dtau), te - t), T(kTrapecioLeastStep));
    T next = t + ss;
    ++m.steps;
    if (!(next > t)) break;
    t = next;
  }
  m.tau = saturate(m.tau);
  return m;
}

struct Counted {
  int calls = 0;
  // A light that changes along the ray (a shadow edge at t = 0.3, a colour ramp), so a light
  // evaluated at the wrong sample would show.
  Rgb<float> operator()(float t) {
    ++calls;
    float lit = t < 0.3f ? 0.25f : 1.f;
    return {lit, lit * (0.5f + t), lit * 2};
  }
};

struct Case {
  float A, B, z0, zd;
  TrapezoidSettings<float> s;
};

std::vector<Case> grid() {
  std::vector<Case> cases;
  for (auto s : {TrapezoidSettings<float>{}, TrapezoidSettings<float>::dome(), TrapezoidSettings<float>{0.5f, 8, 0.002f, 0.1f, 1000}})
    for (float A : {0.f, 0.5f, 50.f, 60.f})
      for (float B : {0.f, 4.f, 200.f, 400.f})
        for (float z0 : {-0.5f, -0.01f, 0.f, 0.05f, 1.f})
          for (float zd : {-1.f, -0.2f, -1e-4f, 0.f, 1e-4f, 0.02f, 0.1f, 0.3f, 0.7f, 1.f}) cases.push_back({A, B, z0, zd, s});
  return cases;
}

TEST(ThesisTrapezoid, EqualsTheListingBitForBitOnAGridOfRays) {
  int lightsSaved = 0, lightsListing = 0, cases = 0;
  for (const Case& c : grid())
    for (float length : {0.f, 1.5f, 6.f})
      for (float jitter : {0.f, 0.37f, 0.999f}) {
        ExponentialDensity<float> air{c.A, c.B};
        float te = trapezoidEnd(length, c.s);
        Counted lightListing, lightVolume, lightTau;
        auto want = listingTrapezoid(air, c.z0, c.zd, te, c.s, jitter, lightListing);
        auto volume = thesisTrapezoid(air, c.z0, c.zd, te, c.s, jitter, lightVolume);
        auto withTau = thesisTrapezoid(air, c.z0, c.zd, te, c.s, jitter, lightTau, TrapezoidOutput::VolumeAndTau);
        SCOPED_TRACE(testing::Message() << "A " << c.A << " B " << c.B << " z0 " << c.z0 << " zd " << c.zd << " te " << te
                                        << " k " << c.s.k << " jitter " << jitter);
        for (size_t ch = 0; ch < 3; ++ch) {
          ASSERT_EQ(volume.volume.color[ch], want.volume.color[ch]);
          ASSERT_EQ(volume.volume.opacity[ch], want.volume.opacity[ch]);
          ASSERT_EQ(withTau.volume.color[ch], want.volume.color[ch]);
          ASSERT_EQ(withTau.volume.opacity[ch], want.volume.opacity[ch]);
        }
        ASSERT_EQ(withTau.tau, want.tau);
        ASSERT_LE(volume.steps, want.steps);
        ASSERT_LE(lightVolume.calls, lightListing.calls);
        lightsSaved += lightListing.calls - lightVolume.calls;
        lightsListing += lightListing.calls;
        ++cases;
      }
  EXPECT_EQ(cases, 3 * 4 * 4 * 5 * 10 * 9);
  // The grid has plenty of empty and opaque air: a good part of the listing's lights are spared.
  EXPECT_GT(lightsSaved, lightsListing / 3);
}

TEST(ThesisTrapezoid, TheDomeRayUpSkipsTheEmptyAirAboveHalfAMetre) {
  // The thesis dome (A 50, B 200) from the camera (z0 = 0) at 30 degrees: the float density is
  // 0 above z = 104 / 200, i.e. past t = 1.04 of the 20 marched; nothing after changes Cv, Ov.
  ExponentialDensity<float> air{50, 200};
  auto s = TrapezoidSettings<float>::dome();
  float te = trapezoidEnd(2000.f, s);
  Counted listingLight, light;
  auto want = listingTrapezoid(air, 0.f, 0.5f, te, s, 0.5f, listingLight);
  auto got = thesisTrapezoid(air, 0.f, 0.5f, te, s, 0.5f, light);
  EXPECT_EQ(got.volume.color, want.volume.color);
  EXPECT_EQ(got.volume.opacity, want.volume.opacity);
  EXPECT_GT(listingLight.calls, 60);  // ~38 steps of 0.5 through the empty air alone
  EXPECT_LT(light.calls, listingLight.calls - 35);
  EXPECT_LT(got.steps, want.steps - 35);
}

TEST(ThesisTrapezoid, TheDenseHorizontalRayStopsOnceOpaque) {
  // Along the ground in dense air (A 100, the shader's other defaults) every step is
  // incrementomin 0.01 with tau 1: the air is opaque (Ov == 1 in float in every channel) after
  // a few dozen of the listing's 10,000 steps. (In thinner air the red opacity can stall just
  // below 1, where (1 - Ov) dO rounds to 0, and the march goes on.)
  ExponentialDensity<float> air{100, 400};
  TrapezoidSettings<float> s;
  float te = trapezoidEnd(2000.f, s);
  Counted listingLight, light;
  auto want = listingTrapezoid(air, 0.f, 0.f, te, s, 0.5f, listingLight);
  auto got = thesisTrapezoid(air, 0.f, 0.f, te, s, 0.5f, light);
  EXPECT_EQ(got.volume.color, want.volume.color);
  EXPECT_EQ(got.volume.opacity, want.volume.opacity);
  EXPECT_EQ(got.volume.opacity, (Rgb<float>{1, 1, 1}));
  EXPECT_GT(want.steps, 9900);
  EXPECT_LT(got.steps, 100);
  EXPECT_LT(light.calls, 100);
}

}  // namespace
}  // namespace ribfarm::atmosphere
