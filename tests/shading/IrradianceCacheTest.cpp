// Ward's interpolation: where a record is valid, what two records give between them, and
// what is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "renderer/shading/IrradianceCache.h"

namespace ribfarm::shading {
namespace {

const Vec3f kUp{0, 1, 0};

TEST(IrradianceCache, ARecordIsItsOwnValueWithinItsRadiusTimesMaxError) {
  IrradianceCache cache;
  const std::vector<IrradianceRecord> one{{{0, 0, 0}, kUp, {0.2f, 0.4f, 0.6f}, 1}};
  cache.add(one);
  ASSERT_EQ(cache.size(), 1u);
  const auto at = cache.lookup({0, 0, 0}, kUp, 0.25f);
  ASSERT_TRUE(at);
  EXPECT_FLOAT_EQ(at->y, 0.4f);
  EXPECT_TRUE(cache.lookup({0.2f, 0, 0}, kUp, 0.25f));   // 0.2 / 1 < 0.25
  EXPECT_FALSE(cache.lookup({0.3f, 0, 0}, kUp, 0.25f));  // past a * R
  EXPECT_TRUE(cache.lookup({0.3f, 0, 0}, kUp, 0.5f));
  // A normal turned by 60 degrees: sqrt(1 - cos) = 0.71, past any maxerror up to 0.7.
  EXPECT_FALSE(cache.lookup({0, 0, 0}, Vec3f{std::sqrt(0.75f), 0.5f, 0}, 0.7f));
  EXPECT_FALSE(cache.lookup({0, 0, 0}, kUp, 0));
  // A huge maxerror is kLargestMaxError: a record reaches no further than its radius.
  EXPECT_FALSE(cache.lookup({1.5f, 0, 0}, kUp, 1e30f));
  EXPECT_FALSE(cache.lookup({0, 0, 0}, kUp, std::numeric_limits<float>::quiet_NaN()));
}

TEST(IrradianceCache, BetweenTwoRecordsTheNearerWeighsMore) {
  IrradianceCache cache;
  const std::vector<IrradianceRecord> two{{{0, 0, 0}, kUp, {1, 1, 1}, 1}, {{1, 0, 0}, kUp, {0, 0, 0}, 1}};
  cache.add(two);
  const auto mid = cache.lookup({0.5f, 0, 0}, kUp, 1);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->x, 0.5f, 1e-6f);
  const auto near0 = cache.lookup({0.25f, 0, 0}, kUp, 1);  // weights 1/0.25 and 1/0.75
  ASSERT_TRUE(near0);
  EXPECT_NEAR(near0->x, 0.75f, 1e-6f);
}

TEST(IrradianceCache, RecordsOfEverySizeAreFoundAndBadOnesAreNotKept) {
  IrradianceCache cache;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<IrradianceRecord> records{{{100, -3, 7}, kUp, {1, 0, 0}, 0.001f},
                                              {{-50, 20, 0}, kUp, {0, 1, 0}, 300},
                                              {{0, 0, 0}, kUp, {1, 1, 1}, 0},
                                              {{nan, 0, 0}, kUp, {1, 1, 1}, 1},
                                              {{0, 0, 0}, kUp, {1, 1, 1}, std::numeric_limits<float>::infinity()}};
  cache.add(records);
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_TRUE(cache.lookup({100, -3, 7.0002f}, kUp, 0.5f));
  EXPECT_TRUE(cache.lookup({50, 20, 0}, kUp, 0.5f));  // 100 from a record of radius 300
  EXPECT_FALSE(cache.lookup({0, 0, 0}, kUp, 0.1f));
}

TEST(IrradianceCache, GradientsCarryARecordToThePointAndNormalAskedFor) {
  IrradianceRecord r{{0, 0, 0}, kUp, {0.5f, 0.5f, 0.5f}, 1};
  for (size_t c = 0; c < 3; ++c) {
    r.gradients.translation[c] = {0.4f, 0, 0};   // brighter towards +x
    r.gradients.rotation[c] = {0, 0, 0.2f * float(c + 1)};  // brighter as N turns about +z
  }
  IrradianceCache cache;
  cache.add(std::vector{r});
  EXPECT_NEAR(cache.lookup({0.25f, 0, 0}, kUp, 1)->x, 0.5f + 0.25f * 0.4f, 1e-6f);
  EXPECT_NEAR(cache.lookup({-0.25f, 0, 0}, kUp, 1)->x, 0.5f - 0.25f * 0.4f, 1e-6f);
  EXPECT_FLOAT_EQ(cache.lookup({0.25f, 0, 0}, kUp, 1, false)->x, 0.5f);
  // Turning up towards -x about +z: cross(up, N) = (0, 0, sin).
  const float a = 0.1f;
  const Vec3f turned{-std::sin(a), std::cos(a), 0};
  const auto at = cache.lookup({0, 0, 0}, turned, 1);
  ASSERT_TRUE(at);
  EXPECT_NEAR(at->x, 0.5f + std::sin(a) * 0.2f, 1e-6f);
  EXPECT_NEAR(at->z, 0.5f + std::sin(a) * 0.6f, 1e-6f);
  // Far enough down the slope, the extrapolation stops at zero.
  r.gradients.translation = {Vec3f{-40, 0, 0}, Vec3f{-40, 0, 0}, Vec3f{-40, 0, 0}};
  IrradianceCache steep;
  steep.add(std::vector{r});
  EXPECT_EQ(steep.lookup({0.5f, 0, 0}, kUp, 1)->x, 0);
}

TEST(IrradianceCache, GradientsThatAreNotFiniteAreDropped) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  IrradianceRecord r{{0, 0, 0}, kUp, {0.5f, 0.5f, 0.5f}, 1};
  r.gradients.translation = {Vec3f{inf, 0, 0}, Vec3f{nan, 0, 0}, Vec3f{0, -inf, 0}};
  r.gradients.rotation = {Vec3f{0, 0, nan}, Vec3f{}, Vec3f{0, 0, -inf}};
  IrradianceCache cache;
  cache.add(std::vector{r, IrradianceRecord{{0, 0, 0}, {nan, 1, 0}, {1, 1, 1}, 1}, IrradianceRecord{{0, 0, 0}, kUp, {inf, 1, 1}, 1}});
  ASSERT_EQ(cache.size(), 1u);
  const auto at = cache.lookup({0.3f, 0, 0}, Vec3f{std::sin(0.2f), std::cos(0.2f), 0}, 1);
  ASSERT_TRUE(at);
  for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite((*at)[c]) && (*at)[c] >= 0) << c << " " << (*at)[c];
  for (int c = 0; c < 3; ++c) EXPECT_EQ((*at)[c], 0.5f);  // its gradients were not finite: zeroed
}

// A lookup at a normal turned almost as far as maxerror 1 lets it (sqrt(1 - cos) < 1), with
// gradients that pull the value down: never below zero, never infinite.
TEST(IrradianceCache, AGrazingLookupStaysFiniteAndNotNegative) {
  IrradianceRecord r{{0, 0, 0}, kUp, {0.5f, 0.5f, 0.5f}, 1};
  r.gradients.rotation = {Vec3f{0, 0, -0.5f}, Vec3f{0, 0, -0.5f}, Vec3f{0, 0, -0.5f}};
  r.gradients.translation = {Vec3f{-2, 0, 0}, Vec3f{-2, 0, 0}, Vec3f{-2, 0, 0}};
  IrradianceCache cache;
  cache.add(std::vector{r});
  const float a = 1.5f;  // radians from up, about +z
  const auto at = cache.lookup({0.01f, 0, 0}, Vec3f{-std::sin(a), std::cos(a), 0}, 1);
  ASSERT_TRUE(at);
  for (int c = 0; c < 3; ++c) EXPECT_EQ((*at)[c], 0) << c;  // 0.5 - 0.5 sin(1.5) - 0.02 < 0
  EXPECT_FALSE(cache.lookup({0, 0, 0}, Vec3f{-1, 0, 0}, 1));  // turned 90 degrees: sqrt(1 - 0) is not below 1
}

}  // namespace
}  // namespace ribfarm::shading
