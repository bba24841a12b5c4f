// BMRT's ray-traced shadows: casts_shadows none, opaque, Os and shade; area lights' penumbrae;
// shadows where the geometry puts them.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

using testing::keepRender;
using testing::orthographicScene;
using testing::rgbAt;

// Camera at z = -5 looking at the floor z = 0 over x, y in [-2, 2]. A light travelling along
// (-1, 0, 1)/sqrt 2 with shadows. An occluder at z = -1 over x in [2, 6], out of the frame, shadows
// x in [1, 5] of the floor.
const std::string kSlantedSun =
    "Attribute \"light\" \"shadows\" [\"on\"]\nLightSource \"distantlight\" 1 \"from\" [1 0 -1] \"to\" [0 0 0]\n";
const std::string kFloor = "Surface \"matte\"\nPolygon \"P\" [-4 -4 0 4 -4 0 4 4 0 -4 4 0]\n";
const std::string kOccluder = "Polygon \"P\" [2 -4 -1 6 -4 -1 6 4 -1 2 4 -1]\n";

int column(float x, int width) { return int((x + 2) / 4 * float(width)); }

// What reaches the shadowed part of the floor, as a fraction of the lit part.
float shadowFraction(const std::string& occluderAttributes) {
  auto im = testing::renderOne(orthographicScene(
      40, 8, "", kSlantedSun + "AttributeBegin\n" + occluderAttributes + "Surface \"constant\"\n" + kOccluder + "AttributeEnd\n" + kFloor));
  float lit = rgbAt(im, column(-1, 40), 4).x, shadowed = rgbAt(im, column(1.5f, 40), 4).x;
  EXPECT_GT(lit, 0.5f);
  return shadowed / lit;
}

TEST(Shadows, CastsShadowsModes) {
  EXPECT_EQ(shadowFraction(""), 0.f);  // the default: opaque objects block
  EXPECT_EQ(shadowFraction("Attribute \"render\" \"string casts_shadows\" [\"opaque\"]\nOpacity [0.5 0.5 0.5]\n"), 0.f);
  EXPECT_EQ(shadowFraction("Attribute \"render\" \"string casts_shadows\" [\"none\"]\n"), 1.f);
  // "Os" (and the default for a transparent object): 1 - Os gets through.
  EXPECT_NEAR(shadowFraction("Opacity [0.5 0.5 0.5]\n"), 0.5f, 1e-5);
  EXPECT_NEAR(shadowFraction("Attribute \"render\" \"string casts_shadows\" [\"Os\"]\nOpacity [0.25 0.25 0.25]\n"), 0.75f, 1e-5);
  // "shade": the occluder's surface shader runs; constant makes Oi = Os.
  EXPECT_NEAR(shadowFraction("Attribute \"render\" \"string casts_shadows\" [\"shade\"]\nOpacity [0.8 0.8 0.8]\n"), 0.2f, 1e-5);
}

TEST(Shadows, LightsWithoutShadowsIgnoreOccluders) {
  auto im = testing::renderOne(orthographicScene(
      40, 8, "", "LightSource \"distantlight\" 1 \"from\" [1 0 -1] \"to\" [0 0 0]\nSurface \"constant\"\n" + kOccluder + kFloor));
  EXPECT_NEAR(rgbAt(im, column(1.5f, 40), 4).x, rgbAt(im, column(-1, 40), 4).x, 1e-6);
}

TEST(Shadows, ASphereShadowsTheEllipseItsGeometryGives) {
  // A sphere of radius 0.5 at (2.5, 0, -1), out of the frame: its shadow along the slanted
  // light is an ellipse centred at (1.5, 0) with half-axes 0.707 in x and 0.5 in y.
  auto im = testing::renderOne(orthographicScene(
      80, 80, "", kSlantedSun + "AttributeBegin\nTranslate 2.5 0 -1\nSphere 0.5 -0.5 0.5 360\nAttributeEnd\n" + kFloor));
  keepRender(im, "shadow_sphere");
  auto at = [&](float x, float y) { return rgbAt(im, column(x, 80), int((2 - y) / 4 * 80)).x; };
  EXPECT_EQ(at(1.5f, 0), 0.f);
  EXPECT_EQ(at(1.0f, 0), 0.f);
  EXPECT_EQ(at(1.5f, 0.4f), 0.f);
  EXPECT_GT(at(0.6f, 0), 0.5f);   // beyond the ellipse's end at x = 0.79
  EXPECT_GT(at(1.5f, 0.6f), 0.5f);  // beyond its side at y = 0.5
}

// The width (world units) of the penumbra an area light of `radius` casts past a straight edge.
float penumbraWidth(float radius, const std::string& name) {
  // A disk light at z = -2 facing the floor (one-sided, so the camera does not see it; turned
  // on again after the block that made it, as RISpec's light list is an attribute); an edge
  // at z = -1 over x >= 0 (one-sided, facing away from the camera). The penumbra on the floor
  // spans x in [-radius, radius].
  auto scene = [&](bool occluded) {
    return orthographicScene(
        200, 20, "PixelSamples 4 4\n",
        "AttributeBegin\nSides 1\nAttribute \"light\" \"integer nsamples\" [8]\nAttribute \"render\" \"string casts_shadows\" [\"none\"]\n"
        "Attribute \"light\" \"shadows\" [\"on\"]\nAreaLightSource \"arealight\" 1 \"intensity\" 4\nSurface \"constant\"\n"
        "Disk -2 " + std::to_string(radius) + " 360\nAttributeEnd\nIlluminate 1 1\n" +
        (occluded ? "AttributeBegin\nSides 1\nPolygon \"P\" [0 -4 -1 4 -4 -1 4 4 -1 0 4 -1]\nAttributeEnd\n" : "") + kFloor);
  };
  auto shadowed = testing::renderOne(scene(true)), open = testing::renderOne(scene(false));
  keepRender(shadowed, name);
  int partial = 0;
  for (int x = 0; x < 200; ++x) {
    float f = rgbAt(shadowed, x, 10).x / rgbAt(open, x, 10).x;
    if (f > 0.1f && f < 0.9f) ++partial;
  }
  return float(partial) * 4 / 200;
}

TEST(Shadows, AreaLightPenumbraGrowsWithTheLight) {
  float small = penumbraWidth(0.25f, "arealight_small"), large = penumbraWidth(0.5f, "arealight_large");
  EXPECT_GT(small, 0.2f);
  EXPECT_LT(small, 0.5f);
  EXPECT_NEAR(large / small, 2.f, 0.5f);
}

TEST(Shadows, AreaLightSamplesAreTheSameForAnyThreadsAndBuckets) {
  // Area-light points and random() derive from the camera sample only.
  const std::string rib = orthographicScene(
      48, 24, "PixelSamples 2 2\n",
      "AttributeBegin\nSides 1\nAttribute \"render\" \"string casts_shadows\" [\"none\"]\nAttribute \"light\" \"shadows\" [\"on\"]\n"
      "AreaLightSource \"arealight\" 1 \"intensity\" 4\nSurface \"constant\"\nDisk -2 0.5 360\nAttributeEnd\nIlluminate 1 1\n"
      "AttributeBegin\nSides 1\nPolygon \"P\" [0 -4 -1 4 -4 -1 4 4 -1 0 4 -1]\nAttributeEnd\n"
      "AttributeBegin\nTranslate -1 0 -2\nSurface \"nubes\" \"float incremento\" 0.5\nSphere 0.5 -0.5 0.5 360\nAttributeEnd\n" + kFloor);
  render::RenderSettings one, many;
  one.threads = 1;
  one.bucketSize = 16;
  many.threads = 2;
  many.bucketSize = 5;
  auto a = testing::renderOne(rib, one), b = testing::renderOne(rib, many);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(a.rgba, b.rgba);
}

}  // namespace
}  // namespace ribfarm::shading
