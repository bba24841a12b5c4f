// Gauss-Legendre rules, the Gauss-Kronrod pair, and the bounded-step quadrature's guarantee.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "renderer/atmosphere/AdaptiveQuadrature.h"
#include "renderer/atmosphere/BoundedStepQuadrature.h"
#include "renderer/atmosphere/GaussLegendre.h"
#include "renderer/atmosphere/Reference.h"
#include "tests/atmosphere/StabilityGrid.h"

namespace ribfarm::atmosphere {
namespace {

TEST(GaussLegendre, RulesIntegratePolynomialsOfDegree2nMinus1Exactly) {
  for (int n = 1; n <= kMaxGaussLegendrePoints; ++n) {
    auto rule = gaussLegendreRule<double>(n);
    ASSERT_EQ(rule.nodes.size(), size_t(n));
    double weights = 0;
    for (double w : rule.weights) weights += w;
    EXPECT_NEAR(weights, 2, 1e-14) << n;
    // integral_0^1 (k + 1) x^k dx = 1 for k = 2n - 1 and 2n - 2.
    for (int k : {2 * n - 2, 2 * n - 1}) {
      double v = gaussLegendre([&](double x) { return (k + 1) * std::pow(x, k); }, 0.0, 1.0, n);
      EXPECT_NEAR(v, 1, 2e-14) << n << " " << k;
    }
  }
  EXPECT_THROW(gaussLegendreRule<float>(65), std::invalid_argument);
  EXPECT_THROW(gaussLegendreRule<float>(0), std::invalid_argument);
}

TEST(GaussLegendre, TauConvergesOnMildAirAndMissesStiffAir) {
  ExponentialDensity<double> air{60, 4};
  double exact = planarReferenceTau(60, 4, 0, 1, 3);
  EXPECT_NEAR(gaussLegendreTau(air, {0, 1, 3}, 16) / exact, 1, 1e-13);
  // B zd te = 1200: the density is gone after 1/400 of the segment; 4 nodes cannot see it.
  double stiff = planarReferenceTau(60, 400, 0, 1, 3);
  EXPECT_GT(std::fabs(gaussLegendreTau<double>({60, 400}, {0, 1, 3}, 4) / stiff - 1), 0.5);
}

TEST(GaussKronrod, PairIsExactToItsDegrees) {
  // K15 integrates degree 22 exactly; the first estimate on one interval is accepted at relTol 1.
  std::vector<double> ends = {-1, 1};
  auto q = adaptiveGaussKronrod<double>([](double x) { return std::pow(x, 22); }, ends, 1.0, 0.0);
  EXPECT_NEAR(q.value, 2.0 / 23, 1e-16);
  EXPECT_EQ(q.evaluations, 15);
  auto g = adaptiveGaussKronrod<double>([](double x) { return std::pow(x, 12) + x; }, ends, 1.0, 0.0);
  EXPECT_LT(g.error, 1e-15);  // G7 is exact to degree 13 too, so K15 - G7 vanishes
}

TEST(GaussKronrod, AdaptsToAPeakAndReportsConvergence) {
  std::vector<double> ends = {0, 1};
  auto q = adaptiveGaussKronrod<double>([](double x) { return 1 / (1e-4 + (x - 0.3) * (x - 0.3)); }, ends, 1e-12, 0.0);
  double exact = 100 * (std::atan(0.7 / 1e-2) + std::atan(0.3 / 1e-2));
  EXPECT_TRUE(q.converged);
  EXPECT_NEAR(q.value / exact, 1, 1e-12);
  EXPECT_GT(q.evaluations, 100);
}

template <class T>
void checkBoundedStepOnGrid(T tolerance) {
  int checked = 0;
  grid::forEachGridPoint([&](double A, double B, double z0, double zd, double te) {
    T a = T(A), b = T(B), z = T(z0), d = T(zd), e = T(te);
    Real ref = planarReferenceTau(a, b, z, d, e);
    auto q = boundedStepTau<T>({a, b}, {z, d, e}, tolerance);
    SCOPED_TRACE(testing::Message() << "A=" << A << " B=" << B << " z0=" << z0 << " zd=" << zd << " te=" << te);
    if (ref >= Real(saturatedTau<T>())) {
      EXPECT_EQ(q.value, saturatedTau<T>());
      return;
    }
    EXPECT_LE(q.errorBound, tolerance);
    // The guarantee covers truncation; rounding adds what the density evaluation's exp costs,
    // |B z| ulps (the conditioning of exp), plus a few ulps per panel sum.
    Real densest = std::max(std::fabs(Real(b) * z), std::fabs(Real(b) * (z + d * e)));
    Real rounding = 16 * Real(std::numeric_limits<T>::epsilon()) * (1 + std::min(densest, Real(1e6)));
    Real allowed = std::max((Real(tolerance) + rounding) * ref, Real(std::numeric_limits<T>::min()));
    EXPECT_LE(std::fabs(Real(q.value) - ref), allowed) << q.value << " vs " << double(ref);
    ++checked;
  });
  EXPECT_GT(checked, 1000);
}

TEST(BoundedStep, WithinRequestedToleranceDouble) {
  for (double tol : {1e-3, 1e-6, 1e-10, 1e-13}) checkBoundedStepOnGrid<double>(tol);
}
TEST(BoundedStep, WithinRequestedToleranceFloat) {
  for (float tol : {1e-2f, 1e-4f, 1e-6f}) checkBoundedStepOnGrid<float>(tol);
}

TEST(BoundedStep, CostDoesNotGrowWithStiffness) {
  // The march stops once the rest of the ray cannot matter, so B = 4e4 costs what B = 4 does.
  auto mild = boundedStepTau<double>({60, 4}, {0, 1, 1e6}, 1e-9);
  auto stiff = boundedStepTau<double>({60, 4e4}, {0, 1, 1e6}, 1e-9);
  EXPECT_EQ(mild.evaluations, stiff.evaluations);
  EXPECT_LE(stiff.evaluations, 50);  // a few 8-point panels and their tail checks
  EXPECT_GT(boundedStepPanelScale(1e-3), boundedStepPanelScale(1e-9));
}

}  // namespace
}  // namespace ribfarm::atmosphere
