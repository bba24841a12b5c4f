#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "renderer/sl/Spline.h"

namespace ribfarm::sl {
namespace {

const std::vector<float> kKnots = {3, 1, 4, 1.5f, 9, 2.6f, 5};  // 7 knots

TEST(Spline, CatmullRomPassesThroughInnerKnots) {
  // 7 knots, 4 segments: knot k+1 is reached at value k/4 (the first and last only shape ends).
  for (int k = 0; k <= 4; ++k)
    EXPECT_NEAR(spline(SplineBasis::CatmullRom, float(k) / 4, kKnots), kKnots[size_t(k + 1)], 1e-5f) << k;
}

TEST(Spline, LinearInterpolatesInnerKnotsLikeCatmullRom) {
  EXPECT_NEAR(spline(SplineBasis::Linear, 0.f, kKnots), 1.f, 1e-6f);
  EXPECT_NEAR(spline(SplineBasis::Linear, 1.f, kKnots), 2.6f, 1e-6f);
  EXPECT_NEAR(spline(SplineBasis::Linear, 0.125f, kKnots), (1.f + 4.f) / 2, 1e-6f);  // halfway in segment 0
}

TEST(Spline, BezierPassesThroughEveryThirdKnot) {
  std::vector<float> k = {0, 5, -5, 2, 7, 7, 1};  // 2 segments
  EXPECT_NEAR(spline(SplineBasis::Bezier, 0.f, k), 0.f, 1e-6f);
  EXPECT_NEAR(spline(SplineBasis::Bezier, 0.5f, k), 2.f, 1e-6f);
  EXPECT_NEAR(spline(SplineBasis::Bezier, 1.f, k), 1.f, 1e-6f);
  EXPECT_NEAR(spline(SplineBasis::Bezier, 0.25f, k), (0 + 3 * 5 + 3 * -5 + 2) / 8.f, 1e-6f);
}

TEST(Spline, BSplineIsTheCubicBSplineAverage) {
  // At a segment start the uniform cubic B-spline is (k0 + 4 k1 + k2) / 6.
  EXPECT_NEAR(spline(SplineBasis::BSpline, 0.f, kKnots), (3 + 4 * 1 + 4) / 6.f, 1e-6f);
  EXPECT_NEAR(spline(SplineBasis::BSpline, 1.f, kKnots), (9 + 4 * 2.6f + 5) / 6.f, 1e-5f);
  std::vector<float> constant(5, 2.5f);
  EXPECT_NEAR(spline(SplineBasis::BSpline, 0.37f, constant), 2.5f, 1e-6f);  // partition of unity
}

TEST(Spline, HermiteUsesValueTangentPairs) {
  std::vector<float> k = {1, 0, 3, 0};  // 1 at 0, 3 at 1, flat tangents
  EXPECT_NEAR(spline(SplineBasis::Hermite, 0.f, k), 1.f, 1e-6f);
  EXPECT_NEAR(spline(SplineBasis::Hermite, 0.5f, k), 2.f, 1e-6f);
  EXPECT_NEAR(spline(SplineBasis::Hermite, 1.f, k), 3.f, 1e-6f);
}

TEST(Spline, ValueIsClampedAndColoursWork) {
  EXPECT_EQ(spline(SplineBasis::CatmullRom, -2.f, kKnots), spline(SplineBasis::CatmullRom, 0.f, kKnots));
  EXPECT_EQ(spline(SplineBasis::CatmullRom, 7.f, kKnots), spline(SplineBasis::CatmullRom, 1.f, kKnots));
  std::vector<Vec3f> colours = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  Vec3f mid = spline(SplineBasis::CatmullRom, 0.5f, colours);
  EXPECT_NEAR(mid.x, 0, 1e-6f);
  EXPECT_NEAR(mid.y, 1, 1e-6f);
  EXPECT_NEAR(mid.z, 0, 1e-6f);
}

TEST(Spline, BasisNamesAndKnotCountErrors) {
  EXPECT_EQ(splineBasisNamed("catmull-rom"), SplineBasis::CatmullRom);
  EXPECT_EQ(splineBasisNamed("bspline"), SplineBasis::BSpline);
  EXPECT_EQ(splineBasisNamed("b-spline"), SplineBasis::BSpline);
  EXPECT_EQ(splineBasisNamed("bezier"), SplineBasis::Bezier);
  EXPECT_EQ(splineBasisNamed("linear"), SplineBasis::Linear);
  EXPECT_EQ(splineBasisNamed("hermite"), SplineBasis::Hermite);
  EXPECT_FALSE(splineBasisNamed("cubic"));
  EXPECT_EQ(splineKnotError(SplineBasis::Bezier, 7), std::nullopt);
  EXPECT_EQ(*splineKnotError(SplineBasis::Bezier, 6), "spline: 6 knots; bezier needs 4, 7, 10, ... (3k + 1)");
  EXPECT_EQ(*splineKnotError(SplineBasis::CatmullRom, 3), "spline: 3 knots; this basis needs at least 4");
  std::vector<float> three = {1, 2, 3};
  EXPECT_THROW(spline(SplineBasis::Linear, 0.5f, three), std::invalid_argument);
}

}  // namespace
}  // namespace ribfarm::sl
