// CSG solids against the set operations: a sphere less a sphere shows the hole and the inside
// of the one taken away, their intersection is the lens, their union the two spheres as they
// are; shadows fall from the result; open surfaces are warned.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "renderer/image/ImageDifference.h"
#include "tests/solids/SolidScenes.h"

namespace ribfarm::render::solids {
namespace {

using testing::pixel;
using testing::renderOne;

constexpr double kPi = std::numbers::pi;

// Sphere A (radius 1 at the origin) and sphere B (radius 0.5 at z = -1, towards the camera,
// which looks down +z from z = -5).
const std::string kA = "Sphere 1 -1 1 360\n";
const std::string kB = "TransformBegin\nTranslate 0 0 -1\nSphere 0.5 -0.5 0.5 360\nTransformEnd\n";

std::string solid(const std::string& operation, const std::string& first, const std::string& second) {
  return "SolidBegin \"" + operation + "\"\nSolidBegin \"primitive\"\n" + first + "SolidEnd\nSolidBegin \"primitive\"\n" +
         second + "SolidEnd\nSolidEnd\n";
}

image::RenderedImage render(const std::string& world, std::vector<std::string>* messages = nullptr,
                            const std::string& surface = "Surface \"constant\"\n", const std::string& options = "") {
  return renderOne(options + orthographic(400, surface + world), {}, messages);
}

float depthAt(const image::RenderedImage& im, float x, float y) {
  return im.depth[size_t(200 - int(y * 100)) * size_t(im.width) + size_t(200 + int(x * 100))];
}

TEST(Csg, DifferenceShowsTheHoleAndTheInsideOfWhatWasTakenAway) {
  std::vector<std::string> messages;
  auto im = render(solid("difference", kA, kB), &messages);
  EXPECT_TRUE(messages.empty()) << messages.front();
  // The outline is A's; at the centre the ray meets B's far side, z = -0.5, inside A.
  EXPECT_NEAR(coverage(im) / (kPi * 100 * 100), 1.0, 0.005);
  EXPECT_NEAR(depthAt(im, 0, 0), 4.5f, 1e-3f);
  // Off the hole, A's own front.
  EXPECT_NEAR(depthAt(im, 0.7f, 0), 5 - std::sqrt(1 - 0.49f), 1e-3f);
  // A minus a sphere around it all leaves nothing.
  auto nothing = render(solid("difference", kA, "Sphere 2 -2 2 360\n"));
  EXPECT_EQ(coverage(nothing), 0);
}

TEST(Csg, IntersectionIsTheLens) {
  auto im = render(solid("intersection", kA, kB));
  // The lens's outline is where B's back meets A's front: sqrt(1 - r^2) = 1 - sqrt(1/4 - r^2),
  // at r^2 = 1/4 - 1/64.
  EXPECT_NEAR(coverage(im) / (kPi * (0.25 - 1.0 / 64) * 100 * 100), 1.0, 0.01);
  EXPECT_NEAR(depthAt(im, 0, 0), 4.f, 1e-3f);  // A's front, inside B
  EXPECT_EQ(alphaAt(im, 0.7f, 0), 0.f);
}

TEST(Csg, UnionIsThePrimitivesAsTheyAre) {
  const std::string lit = "LightSource \"distantlight\" 1 \"from\" [1 1 -1] \"to\" [0 0 0]\nSurface \"plastic\"\n";
  // Every sample shaded: solids do not share shading cells, so neither do the spheres.
  auto csg = render(solid("union", kA, kB), nullptr, lit);
  auto plain = render(kA + kB, nullptr, lit, testing::kEverySampleShaded);
  ASSERT_EQ(csg.rgba.size(), plain.rgba.size());
  // All but a pixel or two where B's silhouette grazes (measured: 2 of 160,000, 64.8 dB).
  size_t differ = 0;
  for (size_t i = 0; i < csg.rgba.size(); i += 4)
    differ += std::fabs(csg.rgba[i] - plain.rgba[i]) > 1e-4f || std::fabs(csg.rgba[i + 3] - plain.rgba[i + 3]) > 1e-4f;
  EXPECT_LE(differ, 4u);
  EXPECT_GT(image::peakSignalToNoise(csg, plain), 60);
}

TEST(Csg, NormalsPointOutOfTheResult) {
  // One-sided, only surfaces facing the camera are seen: the hole's floor is B's inside,
  // whose normal the difference turns towards the camera, so the hole still shows it.
  auto sided = render(solid("difference", kA, kB), nullptr, "Sides 1\nSurface \"constant\"\n");
  EXPECT_NEAR(coverage(sided) / (kPi * 100 * 100), 1.0, 0.005);
  EXPECT_NEAR(depthAt(sided, 0, 0), 4.5f, 1e-3f);
  // Lit from the camera, the floor of the hole at its centre faces the light squarely.
  auto lit = render(solid("difference", kA, kB), nullptr,
                    "LightSource \"distantlight\" 1 \"from\" [0 0 -5] \"to\" [0 0 0]\nSides 1\nSurface \"matte\" \"Ka\" 0\n");
  auto plainSphere = render("Sphere 1 -1 1 360\n", nullptr,
                            "LightSource \"distantlight\" 1 \"from\" [0 0 -5] \"to\" [0 0 0]\nSides 1\nSurface \"matte\" \"Ka\" 0\n");
  EXPECT_NEAR(pixel(lit, 200, 200, 0), pixel(plainSphere, 200, 200, 0), 0.01f);
}

TEST(Csg, ShadowsFallFromTheResult) {
  // A light straight down the view through a difference with a hole right through it (a
  // cylinder-shaped bite of a long thin sphere): the floor behind is lit through the hole.
  const std::string world =
      "Attribute \"light\" \"shadows\" \"on\"\nLightSource \"distantlight\" 1 \"from\" [0 0 -5] \"to\" [0 0 0]\n"
      "Surface \"matte\" \"Ka\" 0\n" +
      solid("difference", kA, "TransformBegin\nScale 0.3 0.3 4\nSphere 1 -1 1 360\nTransformEnd\n") +
      "Polygon \"P\" [-2 -2 2  2 -2 2  2 2 2  -2 2 2]\n";
  auto im = render(world, nullptr, "");
  EXPECT_NEAR(depthAt(im, 0, 0), 7.f, 1e-3f);  // through the hole to the floor
  EXPECT_GT(pixel(im, 200, 200, 0), 0.9f);      // which the light reaches through it too
}

TEST(Csg, OpenSurfacesAreWarned) {
  std::vector<std::string> messages;
  render("\nSolidBegin \"difference\"\nSolidBegin \"primitive\"\nSphere 1 -1 1 360\nSolidEnd\nSolidBegin \"primitive\"\n"
         "Cylinder 0.3 -2 2 360\nSolidEnd\nSolidEnd\n",
         &messages);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find(":15: Cylinder: warning: this solid's surface is not closed"), std::string::npos) << messages[0];
}

TEST(Csg, ASolidOfNothingRendersNothing) {
  std::vector<std::string> messages;
  auto im = render(solid("union", "Sphere 0 0 0 360\n", "Disk 0 0 0\n") + "Sphere 0.5 -0.5 0.5 360\n", &messages);
  EXPECT_NEAR(coverage(im) / (kPi * 50 * 50), 1.0, 0.005);
  EXPECT_TRUE(allFinite(im));
}

TEST(Csg, ThreadsAndBucketSizesGiveIdenticalPixels) {
  const std::string rib = orthographic(
      96, "LightSource \"distantlight\" 1 \"from\" [1 1 -1] \"to\" [0 0 0]\nSurface \"plastic\"\n" +
              solid("difference", kA, kB) + "Translate 1 1 0\n" + solid("intersection", kA, kB));
  const auto reference = expectSameForAnyThreadsAndBuckets(rib);
  ASSERT_EQ(reference.width, 96);
}

TEST(Csg, AScenesOtherPrimitivesAreUntouched) {
  // A solid beside a plain sphere: the plain sphere renders as without the solid.
  auto with = render(solid("difference", kA, kB) + "Translate 1.5 1.5 0\nSphere 0.4 -0.4 0.4 360\n");
  auto without = render("Translate 1.5 1.5 0\nSphere 0.4 -0.4 0.4 360\n");
  EXPECT_EQ(pixel(with, 350, 50, 3), pixel(without, 350, 50, 3));
  EXPECT_EQ(depthAt(with, 1.5f, 1.5f), depthAt(without, 1.5f, 1.5f));
}

}  // namespace
}  // namespace ribfarm::render::solids
