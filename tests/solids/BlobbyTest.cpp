// Blobby against the field it defines: a lone blob's iso-surface is a sphere of half its
// radius, blobs merge across the neck under add and not under max, each operator's surface
// where the field program puts it, repelling planes flatten blobs on the ground their depth
// maps record; a bad code array is an error naming its line and op.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "renderer/geometry/BlobbyField.h"
#include "tests/solids/SolidScenes.h"

namespace ribfarm::render::solids {
namespace {

using testing::renderOne;

constexpr double kPi = std::numbers::pi;
const std::string kIdentity = "1 0 0 0 0 1 0 0 0 0 1 0 ";

std::string at(float x, float y, float z, float scale = 1) {
  return std::to_string(scale) + " 0 0 0 0 " + std::to_string(scale) + " 0 0 0 0 " + std::to_string(scale) + " 0 " +
         std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " 1 ";
}

// At 400 pixels (100 a unit) unless told; errors and extremes need no more than a few.
image::RenderedImage blobby(const std::string& blobbyRequest, std::vector<std::string>* messages = nullptr,
                            const std::string& attributes = "", int res = 400) {
  return renderOne(orthographic(res, "Surface \"constant\"\n" + attributes + blobbyRequest + "\n"), {}, messages);
}

// The radius where a lone blob of unit size, its field scaled by k, meets the threshold 27/64.
double isoRadius(double k) { return std::sqrt(1 - std::cbrt(27.0 / 64 / k)); }

TEST(Blobby, LoneEllipsoidIsTheSphereOfItsIsoRadius) {
  auto im = blobby("Blobby 1 [1001 0] [" + kIdentity + "0 0 0 1] [\"\"]");
  ASSERT_EQ(im.width, 400);
  EXPECT_NEAR(coverage(im) / (kPi * 50 * 50), 1.0, 0.005);
  // Its radius along the rows and columns through its centre: the iso radius 1/2, 50 pixels,
  // within a pixel (edge pixels count by their covered fraction).
  double row = 0, column = 0;
  for (int k = 0; k < 400; ++k) row += testing::pixel(im, k, 200, 3), column += testing::pixel(im, 200, k, 3);
  EXPECT_NEAR(row / 2, 100 * isoRadius(1), 1.0);
  EXPECT_NEAR(column / 2, 100 * isoRadius(1), 1.0);
  // An ellipsoid stretched twice along x: the iso-surface stretches with it.
  auto stretched = blobby("Blobby 1 [1001 0] [2 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]");
  EXPECT_NEAR(coverage(stretched) / (kPi * 100 * 50), 1.0, 0.005);
  EXPECT_EQ(alphaAt(stretched, 0.95f, 0), 1.f);
  EXPECT_EQ(alphaAt(stretched, 0, 0.55f), 0.f);
}

TEST(Blobby, TwoBlobsAddedMergeAcrossTheNeckAndUnderMaxDoNot) {
  // Centres 1.2 apart: each alone reaches 0.5, leaving a gap of 0.2; added, the field at the
  // midpoint is 2 (1 - 0.36)^3 = 0.52, over the threshold.
  const std::string floats = "[" + at(-0.6f, 0, 0) + at(0.6f, 0, 0) + "] [\"\"]";
  auto added = blobby("Blobby 2 [1001 0 1001 16 0 2 0 1] " + floats);
  auto maxed = blobby("Blobby 2 [1001 0 1001 16 2 2 0 1] " + floats);
  EXPECT_EQ(alphaAt(added, 0, 0), 1.f);
  EXPECT_EQ(alphaAt(maxed, 0, 0), 0.f);
  // Max is the two spheres apart; added, the neck fills in and each side swells.
  EXPECT_NEAR(coverage(maxed) / (2 * kPi * 50 * 50), 1.0, 0.005);
  EXPECT_GT(coverage(added), coverage(maxed) * 1.05);
}

TEST(Blobby, EachOperatorPutsTheSurfaceWhereItsFieldMeetsTheThreshold) {
  const double lone = kPi * 50 * 50;
  // multiply by the constant 2, divide by it: the blob's field scaled.
  auto doubled = blobby("Blobby 1 [1001 0 1000 16 1 2 0 1] [" + kIdentity + "0 0 0 1 2] [\"\"]");
  EXPECT_NEAR(coverage(doubled) / (kPi * std::pow(100 * isoRadius(2), 2)), 1.0, 0.01);
  auto halved = blobby("Blobby 1 [1001 0 1000 16 5 0 1] [" + kIdentity + "0 0 0 1 2] [\"\"]");
  EXPECT_NEAR(coverage(halved) / (kPi * std::pow(100 * isoRadius(0.5), 2)), 1.0, 0.02);
  // identity is the blob; negate leaves no surface.
  auto same = blobby("Blobby 1 [1001 0 7 0] [" + kIdentity + "0 0 0 1] [\"\"]");
  EXPECT_NEAR(coverage(same) / lone, 1.0, 0.005);
  auto negated = blobby("Blobby 1 [1001 0 6 0] [" + kIdentity + "0 0 0 1] [\"\"]");
  EXPECT_EQ(coverage(negated), 0);
  // min of two overlapping blobs is their lens; add covers both.
  const std::string pair = "[" + at(-0.2f, 0, 0) + at(0.2f, 0, 0) + "] [\"\"]";
  auto lens = blobby("Blobby 2 [1001 0 1001 16 3 2 0 1] " + pair);
  EXPECT_EQ(alphaAt(lens, 0, 0), 1.f);
  EXPECT_EQ(alphaAt(lens, 0.4f, 0), 0.f);   // inside the right blob alone
  EXPECT_EQ(alphaAt(lens, -0.4f, 0), 0.f);  // inside the left blob alone
  auto both = blobby("Blobby 2 [1001 0 1001 16 0 2 0 1] " + pair);
  EXPECT_EQ(alphaAt(both, 0.6f, 0), 1.f);
  // subtract: a blob of radius 1 bitten on its right by one at x = 1.
  auto bitten = blobby("Blobby 2 [1001 0 1001 16 4 0 1] [" + at(0, 0, 0, 2) + at(1, 0, 0, 1.2f) + "] [\"\"]");
  EXPECT_EQ(alphaAt(bitten, -0.9f, 0), 1.f);
  EXPECT_EQ(alphaAt(bitten, 0.9f, 0), 0.f);
  EXPECT_EQ(alphaAt(bitten, 0, 0.9f), 1.f);
}

TEST(Blobby, SegmentBlobIsACapsule) {
  // Ends at x = -/+0.5, radius 1: the iso-surface is a capsule of radius 0.5, one unit long.
  auto im = blobby("Blobby 1 [1002 0] [-0.5 0 0 0.5 0 0 1 " + kIdentity + "0 0 0 1] [\"\"]");
  EXPECT_NEAR(coverage(im) / ((1.0 + kPi * 0.25) * 100 * 100), 1.0, 0.01);
  EXPECT_EQ(alphaAt(im, 0.95f, 0), 1.f);
  EXPECT_EQ(alphaAt(im, 0, 0.55f), 0.f);
}

TEST(Blobby, BadCodeIsAnErrorNamingTheLineAndTheOp) {
  auto check = [](const std::string& request, const std::string& expected) {
    std::vector<std::string> messages;
    auto im = blobby("\n" + request, &messages, "", 32);
    EXPECT_EQ(coverage(im), 0) << request;
    ASSERT_EQ(messages.size(), 1u) << request;
    // The request is on line 10: after the camera's 6 lines, WorldBegin, Surface and a blank line.
    EXPECT_NE(messages[0].find(":10: Blobby: "), std::string::npos) << messages[0];
    EXPECT_NE(messages[0].find(expected), std::string::npos) << messages[0];
  };
  check("Blobby 1 [1001 0 1005 0] [" + kIdentity + "0 0 0 1] [\"\"]", "op 1 (code index 2): unknown op code 1005");
  check("Blobby 2 [1001 0 1001 0 0 3 0 1] [" + kIdentity + "0 0 0 1] [\"\"]",
        "op 2 (code index 4): operator 0 needs 3 operands; the code array ends after 2");
  check("Blobby 1 [1001 0 0 0] [" + kIdentity + "0 0 0 1] [\"\"]", "op 1 (code index 2): operator 0 needs a positive operand count");
  check("Blobby 1 [1001 0 2 -4 0] [" + kIdentity + "0 0 0 1] [\"\"]", "op 1 (code index 2): operator 2 needs a positive operand count");
  check("Blobby 1 [1001 0 1003 0 14] [" + kIdentity + "0 0 0 1] [\"g.z\"]", "op 1 (code index 2): repelling plane needs the index of 4 floats");
  check("Blobby 1 [1001 0 4 0 1] [" + kIdentity + "0 0 0 1] [\"\"]", "op 1 (code index 2): operand 1 is not an earlier instruction");
  check("Blobby 1 [1001 4] [" + kIdentity + "0 0 0 1] [\"\"]", "op 0 (code index 0): ellipsoid needs the index of 16 floats");
  check("Blobby 1 [1003 2 0] [0 0 0 1] [\"\"]", "op 0 (code index 0): repelling plane needs the index of its depth map");
}

// A depth map looking down on the ground from y = 5 (its view axis is world -y) over x and z in
// [-4, 4], 64 texels a side, recording the ground at height groundAt(x) below each texel.
std::string groundMap(const std::string& name, float (*groundAt)(float x)) {
  const int n = 64;
  OIIO::ImageSpec spec(n, n, 1, OIIO::TypeDesc::FLOAT);
  // Camera x = world x, camera y = world z, camera depth = 5 - world y (rows as RIB writes them).
  const float toCamera[16] = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 5, 1};
  const float toScreen[16] = {0.25f, 0, 0, 0, 0, 0, -1, 0, 0, 0.25f, 0, 0, 0, 0, 5, 1};
  spec.attribute("worldtocamera", OIIO::TypeMatrix44, toCamera);
  spec.attribute("worldtoscreen", OIIO::TypeMatrix44, toScreen);
  std::vector<float> depth(size_t(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) depth[size_t(y) * n + size_t(x)] = 5 - groundAt((float(x) + 0.5f) / n * 8 - 4);
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  auto out = OIIO::ImageOutput::create("tiff");
  EXPECT_TRUE(out && out->open(path, spec));
  out->write_image(OIIO::TypeDesc::FLOAT, depth.data());
  out->close();
  return path;
}

// The rows of `im` over world heights above `y` are those of `reference`.
bool sameAbove(const image::RenderedImage& im, const image::RenderedImage& reference, float y) {
  const size_t rows = size_t(200 - y * 100), row = size_t(im.width) * 4;
  return std::equal(im.rgba.begin(), im.rgba.begin() + std::ptrdiff_t(rows * row), reference.rgba.begin());
}

TEST(Blobby, RepellingPlaneFlattensABlobOnTheGroundItsMapRecords) {
  // A blob over ground at y = -0.3, which its surface (radius 0.5) would reach through: cut-off
  // A = 0.4, barrier B = 0.01, no bulge. Near the ground the repulsion -B/z outweighs the
  // blob's field (at z = 0.01 it is -1), so the bottom is flattened just above the ground; from
  // y = A - 0.3 = 0.1 up the plane has no field and the blob is as it is alone.
  const std::string map = groundMap("flat-ground.tif", [](float) { return -0.3f; });
  const std::string plane = "1003 0 16 0 2 0 1] [" + kIdentity + "0 0 0 1 0.4 0.01 0.1 0] [\"" + map + "\"]";
  std::vector<std::string> messages;
  auto lone = blobby("Blobby 1 [1001 0] [" + kIdentity + "0 0 0 1] [\"\"]");
  auto repelled = blobby("Blobby 2 [1001 0 " + plane, &messages);
  EXPECT_TRUE(messages.empty()) << ::testing::PrintToString(messages);
  EXPECT_EQ(alphaAt(lone, 0, -0.4f), 1.f);
  EXPECT_EQ(alphaAt(repelled, 0, -0.4f), 0.f);   // under the ground
  EXPECT_EQ(alphaAt(repelled, 0, -0.31f), 0.f);
  EXPECT_EQ(alphaAt(repelled, 0, -0.22f), 1.f);  // z = 0.08: the blob's 0.77 against -0.1
  EXPECT_EQ(alphaAt(repelled, 0.3f, -0.22f), 1.f);
  EXPECT_TRUE(sameAbove(repelled, lone, 0.15f));
  EXPECT_LT(coverage(repelled), coverage(lone) * 0.95);
  // A bulge (D = 0.4 peaking at C = 0.1 over the ground, under the threshold on its own) swells
  // the blob where it meets the ground: wider there than the flattened one.
  const std::string bulging = "1003 0 16 0 2 0 1] [" + kIdentity + "0 0 0 1 0.4 0.01 0.1 0.4] [\"" + map + "\"]";
  auto swollen = blobby("Blobby 2 [1001 0 " + bulging);
  EXPECT_EQ(alphaAt(swollen, 0.45f, -0.2f), 1.f);
  EXPECT_EQ(alphaAt(repelled, 0.45f, -0.2f), 0.f);
  EXPECT_TRUE(sameAbove(swollen, lone, 0.15f));
}

TEST(Blobby, RepellingPlaneFollowsTheGroundAcrossItsMap) {
  // Two blobs, the ground at y = -0.3 under the left one (x < 0) and at y = -1 under the
  // right, more than the cut-off below it: only the left one is flattened.
  const std::string map = groundMap("step-ground.tif", [](float x) { return x < 0 ? -0.3f : -1.f; });
  auto im = blobby("Blobby 3 [1001 0 1001 16 1003 0 32 0 3 0 1 2] [" + at(-1, 0, 0) + at(1, 0, 0) + "0.4 0.01 0.1 0] [\"" + map + "\"]");
  EXPECT_EQ(alphaAt(im, -1, -0.4f), 0.f);
  EXPECT_EQ(alphaAt(im, 1, -0.4f), 1.f);
  EXPECT_EQ(alphaAt(im, 1, -0.55f), 0.f);
  // The right blob is the lone blob's disc.
  double right = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 200; x < im.width; ++x) right += testing::pixel(im, x, y, 3);
  EXPECT_NEAR(right / (kPi * 50 * 50), 1.0, 0.005);
}

TEST(Blobby, RepellingPlaneWithAnUnreadableMapWarnsAndRepelsNothing) {
  std::vector<std::string> messages;
  const std::string missing = (std::filesystem::path(::testing::TempDir()) / "no-such-ground.tif").string();
  auto im = blobby("\nBlobby 2 [1001 0 1003 0 16 0 2 0 1] [" + kIdentity + "0 0 0 1 0.4 0.01 0.1 0] [\"" + missing + "\"]", &messages);
  EXPECT_NEAR(coverage(im) / (kPi * 50 * 50), 1.0, 0.005);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find(":10: Blobby: warning: repelling plane's depth map \"" + missing + "\" cannot be read"), std::string::npos)
      << messages[0];
  EXPECT_NE(messages[0].find("that plane repels nothing"), std::string::npos) << messages[0];
}

TEST(Blobby, RepulsionIsTheApplicationNotesProfile) {
  using geometry::BlobbyField;
  EXPECT_EQ(BlobbyField::repulsion(0.5f, 0.5f, 1, 1, 1), 0.f);  // at and above the cut-off
  EXPECT_EQ(BlobbyField::repulsion(2, 0.5f, 1, 1, 1), 0.f);
  // No ease far under the cut-off: the bulge D at z = C, -B/z without one.
  EXPECT_NEAR(BlobbyField::repulsion(1, 1e6f, 0, 1, 3), 3, 1e-4);
  EXPECT_NEAR(BlobbyField::repulsion(0.25f, 1e6f, 0.5f, 1, 0), -2, 1e-4);
  EXPECT_NEAR(BlobbyField::repulsion(2, 1e6f, 0, 1, 3), 0, 1e-4);  // bump(2) = 0
  // Half way to the cut-off the ease halves it; under the ground z is clamped, finite.
  EXPECT_NEAR(BlobbyField::repulsion(0.5f, 1, 0.5f, 1, 0), -0.5f, 1e-5);
  EXPECT_TRUE(std::isfinite(BlobbyField::repulsion(-3, 1, 0.5f, 1, 0)));
  EXPECT_LT(BlobbyField::repulsion(-3, 1, 0.5f, 1, 0), -1e4f);
}

TEST(Blobby, ExtremeMatricesAndDegenerateSegmentsGiveFinitePixels) {
  for (const std::string& request : std::vector<std::string>{
           "Blobby 1 [1001 0] [1e30 0 0 0 0 1e30 0 0 0 0 1e30 0 0 0 0 1] [\"\"]",  // larger than the world
           "Blobby 1 [1001 0] [0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1] [\"\"]",             // zero scale
           "Blobby 1 [1001 0] [1e-30 0 0 0 0 1e-30 0 0 0 0 1e-30 0 0 0 0 1] [\"\"]",  // next to nothing
           "Blobby 1 [1002 0] [0 0 0 0 0 0 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]",  // ends together: a ball
           "Blobby 1 [1002 0] [0 0 0 1 0 0 0 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]",  // radius 0
           "Blobby 2 [1001 0 1001 16 5 0 1] [" + at(0, 0, 0) + at(3, 0, 0) + "] [\"\"]",  // divided by 0 around it
       }) {
    auto im = blobby(request, nullptr, "", 64);
    ASSERT_EQ(im.width, 64) << request;
    EXPECT_TRUE(allFinite(im)) << request;
  }
  // The segment with both ends at the origin is the lone blob's sphere.
  auto ball = blobby("Blobby 1 [1002 0] [0 0 0 0 0 0 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]");
  EXPECT_NEAR(coverage(ball) / (kPi * 50 * 50), 1.0, 0.005);
}

TEST(Blobby, NormalsPointOutOfTheBlob) {
  // One-sided, a surface is seen only from where its normal points: all of the blob shows.
  auto im = blobby("Blobby 1 [1001 0] [" + kIdentity + "0 0 0 1] [\"\"]", nullptr, "Sides 1\n");
  EXPECT_NEAR(coverage(im) / (kPi * 50 * 50), 1.0, 0.005);
  // And lit from the camera, the blob's centre faces the light as a sphere's does.
  auto lit = renderOne(orthographic(400, "LightSource \"distantlight\" 1 \"from\" [0 0 -5] \"to\" [0 0 0]\nSurface \"matte\" \"Ka\" 0\n"
                                         "Sides 1\nBlobby 1 [1001 0] [" + kIdentity + "0 0 0 1] [\"\"]\n"
                                         "Translate 1.5 0 0\nSphere 0.5 -0.5 0.5 360\n"));
  EXPECT_NEAR(testing::pixel(lit, 200, 200, 0), testing::pixel(lit, 350, 200, 0), 0.01);
  EXPECT_NEAR(testing::pixel(lit, 230, 200, 0), testing::pixel(lit, 380, 200, 0), 0.01);
}

TEST(Blobby, VertexVariablesBlendByTheBlobsFields) {
  // A red blob and a blue one merged: each centre is its own colour, the neck a mixture.
  auto im = renderOne(orthographic(400, "Surface \"constant\"\nBlobby 2 [1001 0 1001 16 0 2 0 1] [" + at(-0.6f, 0, 0) +
                                            at(0.6f, 0, 0) + "] [\"\"] \"vertex color Cs\" [1 0 0 0 0 1]\n"));
  const int left = 200 - 60, right = 200 + 60;
  EXPECT_GT(testing::pixel(im, left, 200, 0), 0.95f);
  EXPECT_LT(testing::pixel(im, left, 200, 2), 0.05f);
  EXPECT_GT(testing::pixel(im, right, 200, 2), 0.95f);
  EXPECT_NEAR(testing::pixel(im, 200, 200, 0), 0.5f, 0.02f);
  EXPECT_NEAR(testing::pixel(im, 200, 200, 2), 0.5f, 0.02f);
}

TEST(Blobby, ThreadsAndBucketSizesGiveIdenticalPixels) {
  const std::string rib = orthographic(
      96, "LightSource \"distantlight\" 1 \"from\" [1 1 -1] \"to\" [0 0 0]\nSurface \"plastic\"\n"
          "Blobby 3 [1001 0 1001 16 1002 32 0 3 0 1 2] [" + at(-0.6f, 0, 0) + at(0.6f, 0.3f, 0) +
          "0 -1 0 0 1 0 0.8 " + kIdentity + "0 0 0 1] [\"\"]\n");
  const auto reference = expectSameForAnyThreadsAndBuckets(rib);
  ASSERT_EQ(reference.width, 96);
  EXPECT_GT(coverage(reference), 100);
}

}  // namespace
}  // namespace ribfarm::render::solids
