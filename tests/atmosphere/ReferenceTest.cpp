// The references agree with each other, and the exact form is within 1.5e-7 (float) and
// 1e-15 (double) of them on the whole stability grid.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "renderer/atmosphere/OpticalDepth.h"
#include "renderer/atmosphere/Reference.h"
#include "tests/atmosphere/StabilityGrid.h"

namespace ribfarm::atmosphere {
namespace {

TEST(Reference, TwoLongDoubleQuadraturesAgreeWithTheClosedForm) {
  int compared = 0;
  for (Real B : {1e-9L, 4.0L, 400.0L, 4e4L})
    for (Real z0 : {-2.0L, -0.1L, 0.0L, 1.0L})
      for (Real zd : {1.0L, -1.0L, 1e-4L, -1e-4L, 1e-7L, 0.0L})
        for (Real te : {3.0L, 1e6L}) {
          Real exact = planarReferenceTau(60, B, z0, zd, te);
          if (!(exact > 1e-300L && exact < 1e300L)) continue;  // beyond double: nothing to check
          SCOPED_TRACE(testing::Message() << "B=" << double(B) << " z0=" << double(z0) << " zd=" << double(zd)
                                          << " te=" << double(te));
          Real tanhSinh = planarQuadratureTau(60, B, z0, zd, te, ReferenceRule::TanhSinh);
          Real romberg = planarQuadratureTau(60, B, z0, zd, te, ReferenceRule::Romberg);
          EXPECT_LE(std::fabs(tanhSinh / exact - 1), 1e-12L);
          EXPECT_LE(std::fabs(romberg / exact - 1), 1e-12L);
          EXPECT_LE(std::fabs(romberg / tanhSinh - 1), 1e-12L);
          ++compared;
        }
  EXPECT_GT(compared, 100);
}

// |got - reference| within rel * reference, or below the smallest normal number of T (where
// results are subnormal or zero and no relative accuracy exists); references above the
// saturation cap must give the cap.
template <class T>
void expectWithin(T got, Real reference, double rel) {
  if (reference >= Real(saturatedTau<T>())) {
    EXPECT_EQ(got, saturatedTau<T>());
    return;
  }
  Real allowed = std::max(Real(rel) * reference, Real(std::numeric_limits<T>::min()));
  EXPECT_LE(std::fabs(Real(got) - reference), allowed) << "got " << got << " reference " << double(reference);
}

template <class T>
void checkExactOnGrid(double rel) {
  grid::forEachGridPoint([&](double A, double B, double z0, double zd, double te) {
    // The reference takes the very values T holds, so only the method's error is measured.
    T a = T(A), b = T(B), z = T(z0), d = T(zd), e = T(te);
    SCOPED_TRACE(testing::Message() << "A=" << A << " B=" << B << " z0=" << z0 << " zd=" << zd << " te=" << te);
    expectWithin(exactTau<T>({a, b}, {z, d, e}), planarReferenceTau(a, b, z, d, e), rel);
  });
}

TEST(Reference, ExactFormFloatWithin1_5e7) { checkExactOnGrid<float>(1.5e-7); }
TEST(Reference, ExactFormDoubleWithin1e15) { checkExactOnGrid<double>(1e-15); }

TEST(Reference, ExactFormOnADenseSweepOfDirections) {
  // Beyond the grid: every elevation of a dome ray, where cancellation would show first.
  double worst = 0;
  for (int i = -2000; i <= 2000; ++i) {
    double zd = std::sin(i * 1e-3) * std::pow(10.0, -(i % 7 + 7) % 7);
    for (double B : {4.0, 200.0, 400.0}) {
      Real ref = planarReferenceTau(50, B, 0.01, zd, 19.9999);  // the same doubles, not 0.01L
      double got = exactTau<double>({50, B}, {0.01, zd, 19.9999});
      if (ref >= Real(saturatedTau<double>())) {
        EXPECT_EQ(got, saturatedTau<double>());
        continue;
      }
      worst = std::max(worst, double(std::fabs(got / ref - 1)));
    }
  }
  EXPECT_LE(worst, 1e-15);
}

}  // namespace
}  // namespace ribfarm::atmosphere
