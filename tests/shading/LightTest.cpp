// The light loop: each standard light's shape, ambient light, Illuminate on and off, light
// categories and the __nondiffuse convention.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

using testing::orthographicScene;
using testing::rgbAt;

// The plane z = 0 over the frame with matte (Kd 1, Ka 1) and white Cs.
const std::string kFloor = "Surface \"matte\"\nPolygon \"P\" [-4 -4 0 4 -4 0 4 4 0 -4 4 0]\n";

// Raster column of world x (the frame spans x in [-2, 2]).
int column(float x, int width) { return int((x + 2) / 4 * float(width)); }

TEST(Lights, PointLightFallsOffWithTheSquareOfTheDistance) {
  // A point light 1 above the plane at x = 0: at x = 1 the distance is sqrt 2 and the cosine 1/sqrt 2.
  auto im = testing::renderOne(orthographicScene(
      80, 8, "", "LightSource \"pointlight\" 1 \"from\" [0 0 -1] \"intensity\" 2\n" + kFloor));
  EXPECT_NEAR(rgbAt(im, column(0, 80), 4).x, 2.f, 0.05f);
  EXPECT_NEAR(rgbAt(im, column(1, 80), 4).x, 2.f / 2 / std::sqrt(2.f), 0.05f);
}

TEST(Lights, SpotLightConeEdges) {
  // A spotlight 1 above the plane pointing down, cone 30 degrees with a 10 degree soft edge:
  // full inside tan(20 deg), nothing outside tan(30 deg), in between on the smooth step.
  auto im = testing::renderOne(orthographicScene(
      400, 4, "",
      "LightSource \"spotlight\" 1 \"from\" [0 0 -1] \"to\" [0 0 0] \"coneangle\" 0.5235988 \"conedeltaangle\" "
      "0.1745329 \"beamdistribution\" 0\n" + kFloor));
  auto at = [&](float x) { return rgbAt(im, column(x, 400), 2).x; };
  float inner = std::tan(20 * std::numbers::pi_v<float> / 180), outer = std::tan(30 * std::numbers::pi_v<float> / 180);
  // Inside the inner cone: cos^3 of the angle (1/d^2 and the cosine at the plane), no edge.
  float x = inner - 0.02f;
  float cosine = 1 / std::sqrt(1 + x * x);
  EXPECT_NEAR(at(x), cosine * cosine * cosine, 0.02f);
  EXPECT_EQ(at(outer + 0.02f), 0.f);
  float middle = at((inner + outer) / 2);
  EXPECT_GT(middle, 0.05f);
  EXPECT_LT(middle, at(inner - 0.02f) * 0.95f);
  // Symmetric about the axis.
  EXPECT_NEAR(at(-0.3f), at(0.3f), 0.02f);
}

TEST(Lights, DistantLightFollowsTheCosineAndAmbientAddsKa) {
  // Light at 60 degrees from the normal: cos = 0.5; plus ambient 0.25 through Ka 1.
  auto im = testing::renderOne(orthographicScene(
      8, 8, "",
      "LightSource \"ambientlight\" 1 \"intensity\" 0.25\n"
      "LightSource \"distantlight\" 2 \"from\" [0 0 0] \"to\" [0.8660254 0 0.5]\n" + kFloor));
  EXPECT_NEAR(rgbAt(im, 4, 4).x, 0.75f, 1e-4);
}

TEST(Lights, IlluminateTurnsLightsOffAndOnPerAttributeState) {
  const std::string lights =
      "LightSource \"distantlight\" 1 \"from\" [0 0 -1] \"to\" [0 0 0] \"lightcolor\" [1 0 0]\n"
      "LightSource \"distantlight\" 2 \"from\" [0 0 -1] \"to\" [0 0 0] \"lightcolor\" [0 1 0]\n";
  // Left half: light 2 off; right half: both.
  auto im = testing::renderOne(orthographicScene(
      40, 8, "",
      lights + "AttributeBegin\nIlluminate 2 0\nSurface \"matte\"\nPolygon \"P\" [-4 -4 0 0 -4 0 0 4 0 -4 4 0]\nAttributeEnd\n"
               "Surface \"matte\"\nPolygon \"P\" [0 -4 0 4 -4 0 4 4 0 0 4 0]\n"));
  EXPECT_NEAR(rgbAt(im, 5, 4).x, 1.f, 1e-5);
  EXPECT_EQ(rgbAt(im, 5, 4).y, 0.f);
  EXPECT_NEAR(rgbAt(im, 35, 4).y, 1.f, 1e-5);
  // Illuminate 1 0 before the world's geometry turns a light off for everything after.
  auto off = testing::renderOne(orthographicScene(8, 8, "", lights + "Illuminate 1 0\n" + kFloor));
  EXPECT_EQ(rgbAt(off, 4, 4).x, 0.f);
  EXPECT_NEAR(rgbAt(off, 4, 4).y, 1.f, 1e-5);
}

TEST(Lights, NonDiffuseLightsSkipDiffuseButNotSpecular) {
  const std::string light = "LightSource \"distantlight\" 1 \"from\" [0 0 -1] \"to\" [0 0 0] \"float __nondiffuse\" 1\n";
  auto matte = testing::renderOne(orthographicScene(8, 8, "", light + kFloor));
  EXPECT_EQ(rgbAt(matte, 4, 4).x, 0.f);
  auto metal = testing::renderOne(
      orthographicScene(8, 8, "", light + "Surface \"metal\"\nPolygon \"P\" [-4 -4 0 4 -4 0 4 4 0 -4 4 0]\n"));
  EXPECT_NEAR(rgbAt(metal, 4, 4).x, 1.f, 1e-4);  // the highlight, head on
}

TEST(Lights, UnknownLightShaderIsOff) {
  std::vector<std::string> messages;
  auto im = testing::renderOne(orthographicScene(8, 8, "", "LightSource \"sunshine\" 1\n" + kFloor), {}, &messages);
  EXPECT_TRUE(testing::anyMessage(messages, "unknown light shader \"sunshine\"; the light is off"));
  EXPECT_EQ(rgbAt(im, 4, 4).x, 0.f);
}

}  // namespace
}  // namespace ribfarm::shading
