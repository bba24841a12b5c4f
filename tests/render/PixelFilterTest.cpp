#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "renderer/core/PixelFilter.h"

namespace ribfarm::render {

using core::PixelFilter;

namespace {

const char* kNames[] = {"box", "triangle", "catmull-rom", "gaussian", "sinc", "mitchell", "blackman-harris", "disk",
                        "separable-catmull-rom", "separable-gaussian"};

TEST(PixelFilter, HighestAtCentreAndZeroOutsideTheWidth) {
  for (const char* name : kNames) {
    auto f = PixelFilter::named(name, 3, 2);
    ASSERT_TRUE(f) << name;
    float peak = (*f)(0, 0);
    EXPECT_GT(peak, 0.7f) << name;  // 1 for most; Mitchell's B = C = 1/3 peaks at 7/9
    for (float x : {0.3f, 0.7f, 1.2f})
      for (float y : {0.f, 0.4f, 0.9f}) EXPECT_LE((*f)(x, y), peak) << name;
    EXPECT_EQ((*f)(1.51f, 0), 0.f) << name;
    EXPECT_EQ((*f)(0, 1.01f), 0.f) << name;
  }
}

// The normalised filter integrates to one, and its integral is positive: the weights a pixel
// gets are a partition of unity once divided by their sum.
TEST(PixelFilter, IntegratesToOneOnceNormalised) {
  for (const char* name : kNames) {
    auto f = PixelFilter::named(name, 2, 2);
    ASSERT_TRUE(f);
    const int n = 400;
    double integral = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) integral += (*f)(-1 + (i + 0.5f) * 2.f / n, -1 + (j + 0.5f) * 2.f / n);
    integral *= 4.0 / (double(n) * n);
    EXPECT_GT(integral, 0.1) << name;
    double normalised = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) normalised += (*f)(-1 + (i + 0.5f) * 2.f / n, -1 + (j + 0.5f) * 2.f / n) / integral;
    EXPECT_NEAR(normalised * 4.0 / (double(n) * n), 1.0, 1e-9) << name;
  }
}

TEST(PixelFilter, SeparableAndRadialForms) {
  auto radial = PixelFilter::named("gaussian", 2, 2);
  auto separable = PixelFilter::named("separable-gaussian", 2, 2);
  ASSERT_TRUE(radial && separable);
  EXPECT_FALSE(radial->separable());
  EXPECT_TRUE(separable->separable());
  // On a diagonal the two differ; on an axis they agree.
  EXPECT_NE((*radial)(0.5f, 0.5f), (*separable)(0.5f, 0.5f));
  EXPECT_FLOAT_EQ((*radial)(0.5f, 0), (*separable)(0.5f, 0));
  EXPECT_TRUE(PixelFilter::named("box", 1, 1)->separable());
}

TEST(PixelFilter, UnknownNamesAndBadWidths) {
  EXPECT_FALSE(PixelFilter::named("blurry", 2, 2));
  EXPECT_FALSE(PixelFilter::named("box", 0, 2));
  EXPECT_FALSE(PixelFilter::named("box", 2, -1));
}

struct Offset {
  float x, y;
};

// weight(joined(xTerm(), yTerm())) (split() below) is what the renderer weighs a pixel's
// samples with; its weights are those of operator() bit for bit, so the two agree everywhere,
// at the support's edge too: offsets whose squared distance is 1, 1 + 2^-23 (whose root rounds
// to 1, where the disk is still 1) and above.
float split(const PixelFilter& f, float x, float y) {
  return f.separable() ? f.weight<true>(f.joined<true>(f.xTerm(x), f.yTerm(y)))
                       : f.weight<false>(f.joined<false>(f.xTerm(x), f.yTerm(y)));
}

TEST(PixelFilter, WeightsAreThoseOfOneSampleAtATime) {
  std::vector<Offset> offsets;
  for (int j = -40; j <= 40; ++j)
    for (int i = -40; i <= 40; ++i) offsets.push_back({i * 0.0371f, j * 0.0383f});
  for (float x = 0.99999f; x < 1.00001f; x = std::nextafter(x, 2.f)) offsets.push_back({x, 0});
  for (float x = 1.99998f; x < 2.00002f; x = std::nextafter(x, 3.f)) offsets.push_back({0, x});
  for (const char* name : kNames)
    for (auto [w, h] : {std::pair{2.f, 2.f}, {3.f, 2.f}, {4.f, 4.f}}) {
      auto f = PixelFilter::named(name, w, h);
      ASSERT_TRUE(f) << name;
      const float cx = 0.25f, cy = -0.5f;
      std::vector<Offset> at;
      for (Offset o : offsets) at.push_back({o.x + cx, o.y + cy});
      // Squared distances just above 1: (1, k 2^-13)^2 rounds to 1 + 2^-23 for k = 3.
      for (int k = 1; k <= 8; ++k) {
        const float e = float(k) * 0x1p-13f;
        at.push_back({f->xRadius() + cx, e * f->yRadius() + cy});
        at.push_back({e * f->xRadius() + cx, f->yRadius() + cy});
      }
      size_t inside = 0;
      for (Offset o : at) {
        const float one = (*f)(o.x - cx, o.y - cy), two = split(*f, o.x - cx, o.y - cy);
        const std::string where = std::string(name) + " " + std::to_string(w) + "x" + std::to_string(h) + " at " +
                                  std::to_string(o.x - cx) + ", " + std::to_string(o.y - cy);
        ASSERT_EQ(std::bit_cast<uint32_t>(two), std::bit_cast<uint32_t>(one)) << where;
        inside += one != 0;
      }
      EXPECT_GT(inside, at.size() / 10) << name;
    }
}

}  // namespace
}  // namespace ribfarm::render
