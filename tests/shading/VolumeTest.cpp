// Volume shaders: fog and depthcue on camera rays, the atmosphere of reflected rays, and the
// exterior volume of a mirror on its reflections.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

using testing::keepRender;
using testing::orthographicScene;
using testing::rgbAt;

// White constant squares at z = 0 (left half of the frame) and z = 4 (right half), the camera
// plane at z = -5: 5 and 9 units away.
std::string twoSquares(const std::string& atmosphere) {
  return atmosphere + "Surface \"constant\"\nPolygon \"P\" [-4 -4 0 0 -4 0 0 4 0 -4 4 0]\n"
                      "Polygon \"P\" [0 -4 4 4 -4 4 4 4 4 0 4 4]\n";
}

TEST(Volumes, FogDarkensWithDistance) {
  auto im = testing::renderOne(orthographicScene(80, 16, "", twoSquares("Atmosphere \"fog\" \"distance\" 5\n")));
  keepRender(im, "fog");
  EXPECT_NEAR(rgbAt(im, 20, 8).x, std::exp(-1.f), 1e-4);    // 5 units: exp(-5/5)
  EXPECT_NEAR(rgbAt(im, 60, 8).x, std::exp(-1.8f), 1e-4);   // 9 units
  EXPECT_NEAR(testing::pixel(im, 60, 8, 3), 1.f, 1e-6);     // fog is opaque toward its background
}

TEST(Volumes, DepthCueBlendsOverTheClippingRange) {
  // Clipping 1 21: depth() = (z - 1) / 20, so 0.2 at 5 units and 0.4 at 9.
  auto im = testing::renderOne(orthographicScene(
      80, 16, "Clipping 1 21\n",
      twoSquares("Atmosphere \"depthcue\" \"mindistance\" 0 \"maxdistance\" 1 \"background\" [0 0 1]\n")));
  keepRender(im, "depthcue");
  Vec3f nearer = rgbAt(im, 20, 8), farther = rgbAt(im, 60, 8);
  EXPECT_NEAR(nearer.x, 0.8f, 1e-4);
  EXPECT_NEAR(farther.x, 0.6f, 1e-4);
  EXPECT_NEAR(farther.z, 1.f, 1e-4);  // blended toward the blue background
}

// A mirror at z = 0 facing the camera, and a red square behind the camera at z = -10.
std::string mirrorScene(const std::string& squareAttributes, const std::string& mirrorAttributes) {
  return "AttributeBegin\n" + squareAttributes +
         "Color [1 0 0]\nSurface \"constant\"\nPolygon \"P\" [-9 -9 -10 9 -9 -10 9 9 -10 -9 9 -10]\nAttributeEnd\n" +
         mirrorAttributes + "Surface \"shinymetal\" \"Ka\" 0 \"Ks\" 0 \"Kr\" 1 \"texturename\" \"raytrace\"\n"
                            "Polygon \"P\" [-4 -4 0 -4 4 0 4 4 0 4 -4 0]\n";
}

TEST(Volumes, AtmosphereActsOnReflectedRays) {
  // The reflected ray runs 10 units from the mirror to the red square, whose atmosphere fogs it.
  auto im = testing::renderOne(orthographicScene(8, 8, "", mirrorScene("Atmosphere \"fog\" \"distance\" 5\n", "")));
  EXPECT_NEAR(rgbAt(im, 4, 4).x, std::exp(-2.f), 1e-4);
}

TEST(Volumes, ExteriorActsOnReflectionsOfTheSurfaceThatTraced) {
  // The mirror's normal faces the camera, so its reflections stay in its exterior.
  auto im = testing::renderOne(orthographicScene(8, 8, "", mirrorScene("", "Exterior \"fog\" \"distance\" 10\n")));
  EXPECT_NEAR(rgbAt(im, 4, 4).x, std::exp(-1.f), 1e-4);
  // An Interior shader is not used for reflections.
  auto inside = testing::renderOne(orthographicScene(8, 8, "", mirrorScene("", "Interior \"fog\" \"distance\" 10\n")));
  EXPECT_NEAR(rgbAt(inside, 4, 4).x, 1.f, 1e-5);
}

// A glass sphere of radius 1 at the origin before a white backdrop at z = 4.
std::string glassSphere(const std::string& glassAttributes, float eta) {
  return "AttributeBegin\nSurface \"constant\"\nPolygon \"P\" [-9 -9 4 9 -9 4 9 9 4 -9 9 4]\nAttributeEnd\n" +
         glassAttributes + "Surface \"glass\" \"Ka\" 0 \"Ks\" 0 \"Kr\" 0 \"eta\" " + std::to_string(eta) +
         "\nSphere 1 -1 1 360\n";
}

TEST(Volumes, InteriorActsOnTheRefractedRayInsideTheSurface) {
  const std::string options = "PixelSamples 1 1\n";
  // With eta 1 the refracted ray goes straight through: the backdrop, then the chord of 2
  // through an interior fog of distance 2 that absorbs toward black.
  auto clear = testing::renderOne(orthographicScene(41, 41, options, glassSphere("", 1)));
  EXPECT_NEAR(rgbAt(clear, 20, 20).x, 1.f, 1e-5);
  auto fogged = testing::renderOne(orthographicScene(41, 41, options, glassSphere("Interior \"fog\" \"distance\" 2\n", 1)));
  keepRender(fogged, "glass-interior");
  EXPECT_NEAR(rgbAt(fogged, 20, 20).x, std::exp(-1.f), 2e-3);
  // The glass's Exterior is what the rays leaving it cross: fog there darkens the view more.
  auto outside = testing::renderOne(orthographicScene(41, 41, options, glassSphere("Exterior \"fog\" \"distance\" 2\n", 1)));
  EXPECT_LT(rgbAt(outside, 20, 20).x, 0.5f);
  // At normal incidence glass of index 1.5 passes (1 - 0.04) at each of its two faces.
  auto glass = testing::renderOne(orthographicScene(41, 41, options, glassSphere("", 1.5f)));
  EXPECT_NEAR(rgbAt(glass, 20, 20).x, 0.96f * 0.96f, 2e-3);
}

TEST(Volumes, NoAtmosphereNoVolumeWork) {
  // Without volume shaders a ray's colour is its surface's, exactly.
  auto im = testing::renderOne(orthographicScene(40, 8, "", twoSquares("")));
  EXPECT_EQ(rgbAt(im, 10, 4).x, 1.f);
  EXPECT_EQ(rgbAt(im, 30, 4).x, 1.f);
}

}  // namespace
}  // namespace ribfarm::shading
