#include <gtest/gtest.h>

#include <cmath>

#include "renderer/sl/Noise.h"

namespace ribfarm::sl {
namespace {

// A deterministic spread of sample points (a Weyl sequence), no std::rand.
float weyl(int i, double alpha, double scale) { return float(std::fmod(i * alpha, 1.0) * scale - scale / 2); }

TEST(Noise, HalfAtEveryLatticePoint) {
  for (int x = -3; x <= 3; ++x) {
    EXPECT_EQ(noise(float(x)), 0.5f);
    for (int y = -3; y <= 3; ++y) {
      EXPECT_EQ(noise(float(x), float(y)), 0.5f);
      for (int z = -2; z <= 2; ++z) {
        Vec3f p{float(x), float(y), float(z)};
        EXPECT_EQ(noise(p), 0.5f);
        EXPECT_EQ(noise(p, float(z - x)), 0.5f);
        EXPECT_EQ(noise3(p), Vec3f(0.5f, 0.5f, 0.5f));
        EXPECT_EQ(pnoise(p, Vec3f(4, 4, 4)), 0.5f);
      }
    }
  }
}

TEST(Noise, InUnitIntervalWithMeanHalfAndRealSpread) {
  const int n = 200000;
  double sum1 = 0, sum3 = 0, sum4 = 0;
  float lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    Vec3f p(weyl(i, 0.7548776662, 200), weyl(i, 0.5698402910, 200), weyl(i, 0.4142135624, 200));
    float a = noise(p.x), b = noise(p.x, p.y), c = noise(p), d = noise(p, p.x * 0.37f);
    Vec3f v = noise3(p);
    for (float value : {a, b, c, d, v.x, v.y, v.z}) {
      ASSERT_GE(value, 0.f);
      ASSERT_LE(value, 1.f);
    }
    sum1 += a;
    sum3 += c;
    sum4 += d;
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  EXPECT_NEAR(sum1 / n, 0.5, 0.01);
  EXPECT_NEAR(sum3 / n, 0.5, 0.01);
  EXPECT_NEAR(sum4 / n, 0.5, 0.01);
  EXPECT_LT(lo, 0.2f);  // the range is really used, not a thin band round 0.5
  EXPECT_GT(hi, 0.8f);
}

TEST(Noise, ContinuousAndNotConstant) {
  const float h = 1e-3f;
  float maxJump = 0, maxValueGap = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3f p(weyl(i, 0.7548776662, 20), weyl(i, 0.5698402910, 20), weyl(i, 0.4142135624, 20));
    maxJump = std::max(maxJump, std::fabs(noise(p + Vec3f(h, 0, 0)) - noise(p)));
    maxJump = std::max(maxJump, std::fabs(noise(p.x + h, p.y) - noise(p.x, p.y)));
    maxJump = std::max(maxJump, std::fabs(noise(p, 0.3f + h) - noise(p, 0.3f)));
    maxValueGap = std::max(maxValueGap, std::fabs(noise(p + Vec3f(0.5f, 0, 0)) - noise(p)));
  }
  // The raw gradient noise has slope at most |g| sqrt(N) times the fade's 15/8, so a step of
  // 1e-3 moves it by a few 1e-3 at most; a jump would show as a far larger difference.
  EXPECT_LT(maxJump, 4e-3f);
  EXPECT_GT(maxValueGap, 0.1f);
}

TEST(Noise, ComponentsOfVectorNoiseDiffer) {
  Vec3f v = noise3(Vec3f(0.3f, 1.7f, -2.2f));
  EXPECT_NE(v.x, v.y);
  EXPECT_NE(v.y, v.z);
  EXPECT_NE(noise3(0.3f).x, noise3(0.3f).y);
}

TEST(Noise, NonFiniteAndHugeCoordinatesAreSafe) {
  float nan = std::nanf(""), inf = INFINITY;
  for (float x : {nan, inf, -inf, 1e30f, -3e38f}) {
    float v = noise(Vec3f(x, 0.25f, x));
    EXPECT_GE(v, 0.f);
    EXPECT_LE(v, 1.f);
    float c = cellnoise(Vec3f(x, x, x), x);
    EXPECT_GE(c, 0.f);
    EXPECT_LT(c, 1.f);
  }
}

TEST(PNoise, PeriodicInEveryDimension) {
  for (int i = 0; i < 2000; ++i) {
    Vec3f p(weyl(i, 0.7548776662, 8), weyl(i, 0.5698402910, 8), weyl(i, 0.4142135624, 8));
    EXPECT_NEAR(pnoise(p.x + 5, 5), pnoise(p.x, 5), 2e-5f);
    EXPECT_NEAR(pnoise(p.x, p.y + 3, 4, 3), pnoise(p.x, p.y, 4, 3), 2e-5f);
    EXPECT_NEAR(pnoise(p + Vec3f(0, 0, 6), Vec3f(2, 3, 6)), pnoise(p, Vec3f(2, 3, 6)), 2e-5f);
    EXPECT_NEAR(pnoise(p, p.x + 7, Vec3f(2, 3, 6), 7), pnoise(p, p.x, Vec3f(2, 3, 6), 7), 2e-5f);
    Vec3f a = pnoise3(p + Vec3f(2, 0, 0), Vec3f(2, 3, 6)), b = pnoise3(p, Vec3f(2, 3, 6));
    EXPECT_NEAR(a.z, b.z, 2e-5f);
  }
  // A non-integer period is rounded, and the pattern is not periodic with another period.
  EXPECT_NEAR(pnoise(0.3f + 4, 4.2f), pnoise(0.3f, 4.2f), 2e-5f);
  EXPECT_GT(std::fabs(pnoise(0.3f + 3, 4) - pnoise(0.3f, 4)), 1e-3f);
}

TEST(CellNoise, ConstantInsideEachCellAndDifferentAcross) {
  int changes = 0;
  for (int cell = -20; cell < 20; ++cell) {
    float base = cellnoise(float(cell));
    EXPECT_GE(base, 0.f);
    EXPECT_LT(base, 1.f);
    for (float f : {0.f, 0.1f, 0.5f, 0.999f}) {
      EXPECT_EQ(cellnoise(float(cell) + f), base);
      EXPECT_EQ(cellnoise(Vec3f(float(cell) + f, 2.5f, -0.5f)), cellnoise(Vec3f(float(cell), 2, -1)));
      EXPECT_EQ(cellnoise3(float(cell) + f, 7.9f), cellnoise3(float(cell), 7));
    }
    if (cellnoise(float(cell) + 1) != base) ++changes;
  }
  EXPECT_EQ(changes, 40);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) sum += cellnoise(Vec3f(float(i % 97), float(i / 97), 0.5f), 3.f);
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(Noise, SameValuesOnEveryRun) {
  // Fixed by the integer hash alone: any platform or thread gives these bits.
  EXPECT_EQ(noise(Vec3f(0.5f, 0.25f, 0.125f)), noise(Vec3f(0.5f, 0.25f, 0.125f)));
  EXPECT_NE(noise(Vec3f(0.5f, 0.25f, 0.125f)), 0.5f);
  EXPECT_NE(noise(Vec3f(0.5f, 0.25f, 0.125f)), noise(Vec3f(1.5f, 0.25f, 0.125f)));
}

}  // namespace
}  // namespace ribfarm::sl
