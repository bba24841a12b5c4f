// The standard filters, bases and tokens of ri.h.
#include <cmath>
#include <numbers>

#include "tests/ri/RiTestSupport.h"

namespace ribfarm::ri::test {
namespace {

TEST(RiFilters, FormulasOfTheSpec) {
  EXPECT_FLOAT_EQ(RiGaussianFilter(0, 0, 2, 2), 1.f);
  EXPECT_FLOAT_EQ(RiGaussianFilter(1, 0, 2, 2), std::exp(-2.f));
  EXPECT_FLOAT_EQ(RiGaussianFilter(1, 1, 4, 4), std::exp(-1.f));
  EXPECT_EQ(RiBoxFilter(0.4f, -0.5f, 1, 1), 1.f);
  EXPECT_EQ(RiBoxFilter(0.6f, 0, 1, 1), 0.f);
  EXPECT_FLOAT_EQ(RiTriangleFilter(0, 0, 2, 2), 1.f);
  EXPECT_FLOAT_EQ(RiTriangleFilter(0.5f, 0, 2, 2), 0.5f);
  EXPECT_FLOAT_EQ(RiTriangleFilter(1, 1, 4, 4), 0.25f);
  EXPECT_EQ(RiTriangleFilter(1, 0, 2, 2), 0.f);
  EXPECT_FLOAT_EQ(RiCatmullRomFilter(0, 0, 4, 4), 2.f);
  EXPECT_FLOAT_EQ(RiCatmullRomFilter(1, 0, 4, 4), 0.f);
  EXPECT_FLOAT_EQ(RiCatmullRomFilter(1.5f, 0, 4, 4), -0.125f);
  EXPECT_EQ(RiCatmullRomFilter(2, 0, 4, 4), 0.f);
  EXPECT_FLOAT_EQ(RiSincFilter(0, 0, 4, 4), 1.f);
  EXPECT_FLOAT_EQ(RiSincFilter(0.5f, 0, 4, 4), float(2 / std::numbers::pi));
  EXPECT_NEAR(RiSincFilter(1, 0.5f, 4, 4), 0.f, 1e-7);
}

TEST(RiBasis, StandardMatricesAndSteps) {
  EXPECT_EQ(RiBezierBasis[0][0], -1.f);
  EXPECT_EQ(RiBezierBasis[3][0], 1.f);
  EXPECT_FLOAT_EQ(RiBSplineBasis[3][1], 4.f / 6);
  EXPECT_FLOAT_EQ(RiCatmullRomBasis[1][1], -2.5f);
  EXPECT_EQ(RiHermiteBasis[1][3], -1.f);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(RiPowerBasis[i][j], i == j ? 1.f : 0.f);
  // Each basis evaluates a constant curve to that constant: its columns' weights add to 1 at t=0.
  for (auto* b : {&RiBezierBasis, &RiBSplineBasis, &RiCatmullRomBasis})
    EXPECT_FLOAT_EQ((*b)[3][0] + (*b)[3][1] + (*b)[3][2] + (*b)[3][3], 1.f);
  EXPECT_EQ(RI_BEZIERSTEP, 3);
  EXPECT_EQ(RI_BSPLINESTEP, 1);
  EXPECT_EQ(RI_CATMULLROMSTEP, 1);
  EXPECT_EQ(RI_HERMITESTEP, 2);
  EXPECT_EQ(RI_POWERSTEP, 4);
}

TEST(RiTokens, NameWhatTheyStandFor) {
  EXPECT_STREQ(RI_P, "P");
  EXPECT_STREQ(RI_PW, "Pw");
  EXPECT_STREQ(RI_NP, "Np");
  EXPECT_STREQ(RI_CS, "Cs");
  EXPECT_STREQ(RI_KD, "Kd");
  EXPECT_STREQ(RI_NDC, "NDC");
  EXPECT_STREQ(RI_CONEDELTAANGLE, "conedeltaangle");
  EXPECT_STREQ(RI_PAINTEDPLASTIC, "paintedplastic");
  EXPECT_STREQ(RI_CONSTANTWIDTH, "constantwidth");
  EXPECT_STREQ(RI_CATMULLCLARK, "catmull-clark");
  EXPECT_STREQ(RI_VERBATIM, "verbatim");
  EXPECT_EQ(RI_NULL, nullptr);
  EXPECT_EQ(RI_TRUE, 1);
  EXPECT_EQ(RIE_SYNTAX, 47);
  EXPECT_EQ(RIE_SEVERE, 3);
}

}  // namespace
}  // namespace ribfarm::ri::test
