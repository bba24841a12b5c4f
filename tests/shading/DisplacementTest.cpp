// True displacement (renderer/render/DisplacedSurface.h): displaced surfaces move, grow their
// silhouettes and shadow themselves; Attribute "displacement" "bumponly" keeps the bump.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

using render::RenderSettings;

using testing::coverage;
using testing::luminance;
using testing::orthographicScene;
using testing::pixel;
using testing::rgbAt;

// The shaders of these tests, in the scratch directory, and the option that finds them.
std::string shaderPath() {
  return testing::scratchShaders({
      {"push", "displacement push(float Km = 0.25) {\n  P += Km * normalize(N);\n  N = calculatenormal(P);\n}\n"},
      {"ridges", "displacement ridges(float Km = 0.15; float freq = 6) {\n"
                 "  P += Km * abs(sin(s * freq * PI)) * normalize(N);\n  N = calculatenormal(P);\n}\n"},
      {"explode", "displacement explode(float Km = 1e30) {\n  P += Km * normalize(N);\n  N = calculatenormal(P);\n}\n"},
      {"divide", "displacement divide(float zero = 0) {\n  P += normalize(N) / zero;\n  N = calculatenormal(P) / zero;\n}\n"},
  });
}

// 100 x 100 pixels over [-2, 2]^2: 25 pixels a unit.
std::string sphereScene(const std::string& attributes) {
  return orthographicScene(100, 100, shaderPath() + "PixelSamples 4 4\n", "Surface \"matte\"\n" + attributes + "Sphere 1 -1 1 360\n");
}

std::vector<std::string> warningsAbout(const std::vector<std::string>& messages, const std::string& words) {
  std::vector<std::string> found;
  for (const std::string& m : messages)
    if (m.find(words) != std::string::npos) found.push_back(m);
  return found;
}

TEST(Displacement, ASphereSilhouetteGrowsByTheDisplacement) {
  const double pixelsPerUnit = 25;
  auto plain = testing::renderOne(sphereScene(""));
  auto pushed = testing::renderOne(sphereScene("Attribute \"displacementbound\" \"sphere\" [0.3]\nDisplacement \"push\"\n"));
  testing::keepRender(pushed, "displaced-sphere");
  const double disk = [&](double r) { return std::numbers::pi * r * r * pixelsPerUnit * pixelsPerUnit; }(1);
  const double grown = std::numbers::pi * 1.25 * 1.25 * pixelsPerUnit * pixelsPerUnit;
  EXPECT_NEAR(coverage(plain), disk, 0.01 * disk);
  EXPECT_NEAR(coverage(pushed), grown, 0.01 * grown);
  // The radius from the covered area, against the analytic 1.25 (a twenty-fifth of a unit a pixel).
  EXPECT_NEAR(std::sqrt(coverage(pushed) / std::numbers::pi) / pixelsPerUnit, 1.25, 0.01);
}

TEST(Displacement, ABoundSmallerThanTheDisplacementWarnsWithTheMeasuredBound) {
  std::vector<std::string> within, past;
  testing::renderOne(sphereScene("Attribute \"displacementbound\" \"sphere\" [0.3]\nDisplacement \"push\"\n"), {}, &within);
  EXPECT_TRUE(warningsAbout(within, "displacementbound").empty());
  testing::renderOne(sphereScene("Attribute \"displacementbound\" \"sphere\" [0.1]\nDisplacement \"push\"\n"), {}, &past);
  auto warned = warningsAbout(past, "displacementbound");
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find(":12: Sphere: warning: the displacement reaches 0.25 in \"object\" space, past Attribute "
                           "\"displacementbound\" \"sphere\" 0.1; the surface is displaced by all of it"),
            std::string::npos)
      << warned[0];
  // Measured in the space the bound names: a sphere scaled by 2 moves 0.25 of its object space, 0.5 of world.
  std::vector<std::string> scaled;
  testing::renderOne(sphereScene("Scale 0.5 0.5 0.5\nAttribute \"displacementbound\" \"sphere\" [0.1] \"coordinatesystem\" "
                                 "[\"world\"]\nDisplacement \"push\"\n"),
                     {}, &scaled);
  warned = warningsAbout(scaled, "displacementbound");
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find("reaches 0.25 in \"world\" space"), std::string::npos) << warned[0];
}

// A plane under a grazing light: the ridges the shader raises shadow the troughs beside them,
// which shadows on or off then tell apart; bumped alone, the flat plane shadows nothing.
image::RenderedImage ridgedPlane(bool shadows, bool bumpOnly) {
  const std::string light = std::string("Attribute \"light\" \"shadows\" \"") + (shadows ? "on" : "off") +
                            "\"\nLightSource \"distantlight\" 1 \"from\" [-3 0 -1] \"to\" [0 0 0]\n"
                            "LightSource \"ambientlight\" 2 \"intensity\" 0.05\n";
  // Every sample shaded: the troughs' shadow edges counted as the samples see them.
  return testing::renderOne(orthographicScene(
      80, 80, shaderPath() + testing::kEverySampleShaded,
      light + "Surface \"matte\"\nAttribute \"displacementbound\" \"sphere\" [0.15]\n" +
          (bumpOnly ? "Attribute \"displacement\" \"bumponly\" [1]\n" : "") +
          "Displacement \"ridges\"\nPatch \"bilinear\" \"P\" [-2 2 0  2 2 0  -2 -2 0  2 -2 0]\n"));
}

int pixelsDiffering(const image::RenderedImage& a, const image::RenderedImage& b, float by) {
  int n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) n += std::fabs(luminance(rgbAt(a, x, y)) - luminance(rgbAt(b, x, y))) > by;
  return n;
}

TEST(Displacement, DisplacedBumpsShadowThemselves) {
  auto lit = ridgedPlane(false, false), shadowed = ridgedPlane(true, false);
  testing::keepRender(shadowed, "displaced-ridges-shadowed");
  EXPECT_GT(pixelsDiffering(lit, shadowed, 0.05f), 80 * 80 / 10);  // the troughs behind the ridges
  auto bumpLit = ridgedPlane(false, true), bumpShadowed = ridgedPlane(true, true);
  EXPECT_EQ(pixelsDiffering(bumpLit, bumpShadowed, 0.f), 0);
  EXPECT_GT(pixelsDiffering(bumpLit, lit, 0.05f), 0);  // the bump does shade, unshadowed
}

TEST(Displacement, BumpOnlyKeepsTheSilhouette) {
  auto plain = testing::renderOne(sphereScene(""));
  auto bumped = testing::renderOne(
      sphereScene("Attribute \"displacement\" \"bumponly\" [1]\nAttribute \"displacementbound\" \"sphere\" [0.3]\nDisplacement \"push\"\n"));
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) ASSERT_EQ(pixel(plain, x, y, 3), pixel(bumped, x, y, 3)) << x << "," << y;
}

std::string determinismScene() {
  return orthographicScene(
      64, 64, shaderPath() + "PixelSamples 2 2\n",
      "Attribute \"light\" \"shadows\" \"on\"\nLightSource \"distantlight\" 1 \"from\" [-3 1 -1] \"to\" [0 0 0]\n"
      "Surface \"plastic\"\nAttribute \"displacementbound\" \"sphere\" [0.3]\nDisplacement \"ridges\"\n"
      "Patch \"bilinear\" \"P\" [-2 2 1  2 2 1  -2 -2 1  2 -2 1]\nSphere 0.8 -0.8 0.8 360\n");
}

TEST(Displacement, ThreadsAndBucketSizesGiveIdenticalPixels) {
  const std::string rib = determinismScene();
  RenderSettings base;
  base.threads = 1;
  base.bucketSize = 16;
  auto reference = testing::renderOne(rib, base);
  ASSERT_EQ(reference.width, 64);
  for (int threads : {1, 2, 4})
    for (int bucket : {7, 32, 64}) {
      RenderSettings s;
      s.threads = threads;
      s.bucketSize = bucket;
      auto im = testing::renderOne(rib, s);
      EXPECT_EQ(im.rgba, reference.rgba) << threads << " threads, bucket " << bucket;
    }
}

// The farm's buckets are crop windows: the grids follow the whole image, not the window.
TEST(Displacement, CropWindowsTiledOverTheFrameReproduceIt) {
  auto full = testing::renderOne(determinismScene());
  ASSERT_EQ(full.width, 64);
  const float cuts[] = {0, 0.4f, 1};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      RenderSettings s;
      s.crop = std::array<float, 4>{cuts[i], cuts[i + 1], cuts[j], cuts[j + 1]};
      auto tile = testing::renderOne(determinismScene(), s);
      ASSERT_GT(tile.width, 0);
      for (int y = tile.y0; y < tile.y0 + tile.height; ++y)
        for (int x = tile.x0; x < tile.x0 + tile.width; ++x)
          for (int c = 0; c < 4; ++c) ASSERT_EQ(pixel(tile, x, y, c), pixel(full, x, y, c)) << x << "," << y;
    }
}

// Displacement to 1e30 or through a division by zero: no NaN or infinity reaches a pixel, and
// the points sent past any sensible size are named.
TEST(Displacement, HugeAndUndefinedDisplacementLeavesFinitePixels) {
  for (const char* shader : {"explode", "divide"}) {
    std::vector<std::string> messages;
    auto im = testing::renderOne(sphereScene(std::string("Displacement \"") + shader + "\"\n"), {}, &messages);
    ASSERT_EQ(im.width, 100) << shader;
    for (float v : im.rgba) ASSERT_TRUE(std::isfinite(v)) << shader;
    EXPECT_GT(coverage(im), 0) << shader;
    if (std::string(shader) == "explode")
      EXPECT_EQ(warningsAbout(messages, "they stay undisplaced").size(), 1u);
  }
}

TEST(Displacement, InstancesOfADisplacedSphereGrowEach) {
  auto im = testing::renderOne(orthographicScene(
      100, 100, shaderPath() + "PixelSamples 4 4\n",
      "ObjectBegin 1\nAttribute \"displacementbound\" \"sphere\" [0.3]\nDisplacement \"push\"\nSphere 0.5 -0.5 0.5 360\nObjectEnd\n"
      "AttributeBegin\nTranslate -1 0 0\nObjectInstance 1\nAttributeEnd\nAttributeBegin\nTranslate 1 0 0\nObjectInstance 1\nAttributeEnd\n"));
  const double grown = 2 * std::numbers::pi * 0.75 * 0.75 * 25 * 25;
  EXPECT_NEAR(coverage(im), grown, 0.01 * grown);
}

// A deforming displaced patch: each motion sample displaced on the same grid, blurred between.
TEST(Displacement, ADeformingPatchIsDisplacedAtEachSample) {
  std::vector<std::string> messages;
  auto im = testing::renderOne(
      orthographicScene(100, 100, shaderPath() + "PixelSamples 4 4\nShutter 0 1\n",
                        "Attribute \"displacementbound\" \"sphere\" [0.3]\nDisplacement \"push\" \"Km\" 0.1\n"
                        "MotionBegin [0 1]\nPatch \"bilinear\" \"P\" [-1 1 0  1 1 0  -1 -1 0  1 -1 0]\n"
                        "Patch \"bilinear\" \"P\" [0 1 0  2 1 0  0 -1 0  2 -1 0]\nMotionEnd\n"),
      {}, &messages);
  EXPECT_TRUE(warningsAbout(messages, "first sample").empty()) << (messages.empty() ? "" : messages[0]);
  EXPECT_EQ(pixel(im, 62, 50, 3), 1.f);           // x = 0.5: covered all the shutter
  EXPECT_NEAR(pixel(im, 30, 50, 3), 0.22f, 0.1f);  // x = -0.78: covered over its first 0.22
  EXPECT_NEAR(pixel(im, 87, 50, 3), 0.5f, 0.1f);  // x = 1.5: covered over the second half of the shutter
}

TEST(Displacement, AFamilyNotDicedKeepsTheBumpAndSaysSo) {
  std::vector<std::string> messages;
  auto im = testing::renderOne(
      orthographicScene(40, 40, shaderPath(), "Displacement \"push\"\nPoints \"P\" [0 0 0] \"constantwidth\" [2]\n"), {}, &messages);
  auto warned = warningsAbout(messages, "does not move Points primitives");
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NEAR(coverage(im), 3.14159 * 10 * 10, 15);  // a disc of radius 1 (10 pixels), not grown
}

}  // namespace
}  // namespace ribfarm::shading
