// Area lights against the analytic case: a disk of radius R facing a floor point at height h
// on its axis. The arealight shader sends I cos(emitter) / d^2 from each point, so its integral
// over the disk is the disk's projected solid angle times I, pi I R^2 / (h^2 + R^2), and the
// average of its samples (BMRT's convention, the default) that over the disk's area.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

using testing::orthographicScene;
using testing::rgbAt;

constexpr float kHeight = 2, kIntensity = 8;
constexpr int kSize = 40;  // pixels 0.1 wide: the four at the centre lie within 0.07 of the axis

// The floor's light at the centre of a 40 x 40 render, a disk light of `radius` at z = -2
// facing the floor z = 0 (one-sided, so the camera does not see it), under `attributes`. Every
// camera sample is shaded, so that the four pixels average 4 x 4 x 64 samples of the light.
float lightOnAxis(float radius, const std::string& attributes, std::vector<std::string>* messages = nullptr) {
  const std::string rib = orthographicScene(
      kSize, kSize, "PixelSamples 4 4\n" + testing::kEverySampleShaded,
      "AttributeBegin\nSides 1\nAttribute \"light\" \"integer nsamples\" [64]\n" + attributes +
          "AreaLightSource \"arealight\" 1 \"intensity\" " + std::to_string(kIntensity) + "\nSurface \"constant\"\nDisk " +
          std::to_string(-kHeight) + " " + std::to_string(radius) + " 360\nAttributeEnd\nIlluminate 1 1\n" +
          "Surface \"matte\"\nPolygon \"P\" [-4 -4 0 4 -4 0 4 4 0 -4 4 0]\n");
  auto im = testing::renderOne(rib, {}, messages);
  float sum = 0;
  for (int y = kSize / 2 - 1; y <= kSize / 2; ++y)
    for (int x = kSize / 2 - 1; x <= kSize / 2; ++x) sum += rgbAt(im, x, y).x;
  return sum / 4;
}

float projectedSolidAngle(float radius) {
  return std::numbers::pi_v<float> * radius * radius / (kHeight * kHeight + radius * radius);
}

// Prints the render's error against the formula, and checks it is within 2%.
void expectNear(float rendered, float expected, const char* weight, float radius) {
  std::printf("%s, radius %.2f: %.5f against %.5f (%+.2f%%)\n", weight, radius, rendered, expected,
              100 * (rendered - expected) / expected);
  EXPECT_NEAR(rendered, expected, 0.02f * expected) << weight << ", radius " << radius;
}

TEST(AreaLights, ADiskAveragesItsSamplesByDefaultAsBmrtDoes) {
  for (float radius : {0.25f, 0.5f, 1.f, 2.f}) {
    const float expected = kIntensity * projectedSolidAngle(radius) / (std::numbers::pi_v<float> * radius * radius);
    expectNear(lightOnAxis(radius, ""), expected, "average", radius);
  }
  // A small disk is a point light of its intensity at its centre, whatever its size.
  expectNear(lightOnAxis(0.01f, ""), kIntensity / (kHeight * kHeight), "average", 0.01f);
  EXPECT_EQ(lightOnAxis(0.5f, "Attribute \"light\" \"areaweight\" \"average\"\n"), lightOnAxis(0.5f, ""));
}

TEST(AreaLights, AreaWeightGivesTheDiskItsProjectedSolidAngle) {
  for (float radius : {0.25f, 0.5f, 1.f, 2.f}) {
    expectNear(lightOnAxis(radius, "Attribute \"light\" \"string areaweight\" [\"area\"]\n"),
               kIntensity * projectedSolidAngle(radius), "area", radius);
  }
}

TEST(AreaLights, AnUnknownAreaWeightWarnsAtTheLightAndAverages) {
  std::vector<std::string> messages;
  const float light = lightOnAxis(0.5f, "Attribute \"light\" \"areaweight\" \"sum\"\n", &messages);
  EXPECT_EQ(light, lightOnAxis(0.5f, ""));
  bool warned = false;
  for (const std::string& m : messages)
    warned |= m.find("AreaLightSource") != std::string::npos &&
              m.find("\"areaweight\" \"sum\" is neither \"average\" nor \"area\"") != std::string::npos;
  EXPECT_TRUE(warned) << ::testing::PrintToString(messages);
}

// A light's points on the floor itself (d = 0 and a grazing cosine) and a disk too small to
// have an area: every pixel finite, the light nowhere negative.
TEST(AreaLights, DegenerateDisksLeaveEveryPixelFinite) {
  for (const std::string& disk : {std::string("Disk 0 1 360\n"), std::string("Disk -2 1e-30 360\n")})
    for (const char* weight : {"average", "area"}) {
      const std::string rib = orthographicScene(
          16, 16, "",
          std::string("AttributeBegin\nAttribute \"light\" \"areaweight\" \"") + weight +
              "\"\nAreaLightSource \"arealight\" 1\nSurface \"constant\"\n" + disk + "AttributeEnd\nIlluminate 1 1\n" +
              "Surface \"matte\"\nPolygon \"P\" [-4 -4 0 4 -4 0 4 4 0 -4 4 0]\n");
      auto im = testing::renderOne(rib);
      ASSERT_FALSE(im.rgba.empty());
      for (float v : im.rgba) {
        ASSERT_TRUE(std::isfinite(v)) << disk << weight;
        ASSERT_GE(v, 0.f) << disk << weight;
      }
    }
}

}  // namespace
}  // namespace ribfarm::shading
