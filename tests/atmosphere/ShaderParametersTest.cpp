#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "renderer/atmosphere/ShaderParameters.h"

namespace ribfarm::atmosphere {
namespace {

TEST(ShaderParameters, NonFiniteValuesAreRejectedWithTheirName) {
  std::vector<float> good = {60, 400};
  EXPECT_EQ(checkFiniteParameter("cielo", "densidad", good), std::nullopt);
  std::vector<float> nan = {std::nanf("")};
  EXPECT_EQ(*checkFiniteParameter("cielo", "densidad", nan),
            "shader \"cielo\": parameter \"densidad\" is NaN; shader parameters must be finite");
  std::vector<float> colour = {1, INFINITY, 1};
  EXPECT_EQ(*checkFiniteParameter("cielo_trapecio", "colorilum", colour),
            "shader \"cielo_trapecio\": parameter \"colorilum\" is +Inf (value 2 of 3); shader parameters must be finite");
  std::vector<float> minus = {-INFINITY};
  EXPECT_NE(checkFiniteParameter("nubes", "incremento", minus)->find("is -Inf"), std::string::npos);
}

TEST(ShaderParameters, SkyDensityMustBeNonNegative) {
  EXPECT_EQ(checkSkyDensity("cielo", 60, 400), std::nullopt);
  EXPECT_EQ(checkSkyDensity("cielo", 0, -5), std::nullopt);
  EXPECT_EQ(*checkSkyDensity("cielo", -1, 400),
            "shader \"cielo\": parameter \"densidad\" is negative (-1.000000); a density must be >= 0");
  EXPECT_NE(checkSkyDensity("cielo", 60, std::nanf(""))->find("\"decremento\" is NaN"), std::string::npos);
}

}  // namespace
}  // namespace ribfarm::atmosphere
