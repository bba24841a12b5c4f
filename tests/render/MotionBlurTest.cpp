// Motion blur checked against the time average it must equal: a pixel's coverage is the
// fraction of the shutter during which the moving primitive covers it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>

#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::render {
namespace {

using testing::pixel;
using testing::renderOne;

// A 160x80 orthographic view of [-4,4]x[-2,2] (20 pixels a unit), box-filtered so each
// pixel holds only its own 64 samples, stratified in time.
std::string view(const std::string& shutter, const std::string& world) {
  return "Format 160 80 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\n" + shutter +
         "Projection \"orthographic\"\nScreenWindow -4 4 -2 2\n"
         "WorldBegin\nTranslate 0 0 5\nSurface \"constant\"\n" + world + "WorldEnd\n";
}

// Fraction of [0, 1] during which a disc of radius r centred at (x0 + d t, 0) covers (x, y).
double sweptCoverage(double x, double y, double r, double x0, double d) {
  if (std::fabs(y) >= r) return 0;
  double h = std::sqrt(r * r - y * y);
  // |x - x0 - d t| < h  <=>  t in ((x - x0 - h)/d, (x - x0 + h)/d)
  double a = (x - x0 - h) / d, b = (x - x0 + h) / d;
  return std::max(0.0, std::min(b, 1.0) - std::max(a, 0.0));
}

// Mean absolute difference between the image's alpha and the analytic coverage of a unit
// sphere swept from x = -2 to x = 2; also the peak coverage seen.
struct Comparison {
  double meanError = 0, maxAlpha = 0, total = 0, expectedTotal = 0;
};
Comparison compareSweep(const image::RenderedImage& im) {
  Comparison c;
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      double wx = -4 + (x + 0.5) / 20.0, wy = 2 - (y + 0.5) / 20.0;
      double expected = sweptCoverage(wx, wy, 1, -2, 4);
      double alpha = pixel(im, x, y, 3);
      c.meanError += std::fabs(alpha - expected);
      c.maxAlpha = std::max(c.maxAlpha, alpha);
      c.total += alpha;
      c.expectedTotal += expected;
      ++n;
    }
  c.meanError /= n;
  return c;
}

TEST(MotionBlur, MovingSphereCoverageIsTheTimeAverage) {
  auto im = renderOne(view("Shutter 0 1\n",
                           "MotionBegin [0 1]\nTranslate -2 0 0\nTranslate 2 0 0\nMotionEnd\nSphere 1 -1 1 360\n"));
  ASSERT_EQ(im.width, 160);
  Comparison c = compareSweep(im);
  EXPECT_NEAR(c.total / c.expectedTotal, 1.0, 0.005);
  EXPECT_LT(c.meanError, 0.004);  // over all pixels, most of them empty
  EXPECT_NEAR(c.maxAlpha, 0.5, 0.05);  // along the middle of the streak the sphere is there half the time
  // Analytic coverage at the streak's centre and its tail.
  EXPECT_NEAR(pixel(im, 80, 40, 3), 0.5, 0.04);
  EXPECT_NEAR(pixel(im, 18, 40, 3), sweptCoverage(-4 + 18.5 / 20, -0.025, 1, -2, 4), 0.04);
}

TEST(MotionBlur, ClosedShutterRendersTheFirstSample) {
  auto im = renderOne(view("", "MotionBegin [0 1]\nTranslate -2 0 0\nTranslate 2 0 0\nMotionEnd\nSphere 1 -1 1 360\n"));
  EXPECT_EQ(pixel(im, 40, 40, 3), 1.f);  // x = -2: the sphere at its first position
  EXPECT_EQ(pixel(im, 120, 40, 3), 0.f);
}

TEST(MotionBlur, DeformingMeshMatchesTheSameMotionAsATransform) {
  // A square moving 4 units right, once as a deformation and once as a moving transform.
  const std::string at0 = "Polygon \"P\" [-2.5 -0.5 0  -1.5 -0.5 0  -1.5 0.5 0  -2.5 0.5 0]\n";
  const std::string at1 = "Polygon \"P\" [1.5 -0.5 0  2.5 -0.5 0  2.5 0.5 0  1.5 0.5 0]\n";
  auto deformed = renderOne(view("Shutter 0 1\n", "MotionBegin [0 1]\n" + at0 + at1 + "MotionEnd\n"));
  auto moved = renderOne(view("Shutter 0 1\n", "MotionBegin [0 1]\nTranslate 0 0 0\nTranslate 4 0 0\nMotionEnd\n" + at0));
  ASSERT_EQ(deformed.width, 160);
  ASSERT_EQ(moved.width, 160);
  double worst = 0;
  for (int x = 0; x < 160; ++x) {
    double wx = -4 + (x + 0.5) / 20.0;
    double expected = std::max(0.0, std::min((wx + 2.5) / 4, 1.0) - std::max((wx + 1.5) / 4, 0.0));
    for (int y : {35, 40, 44}) {
      worst = std::max(worst, std::fabs(pixel(deformed, x, y, 3) - expected));
      EXPECT_NEAR(pixel(deformed, x, y, 3), pixel(moved, x, y, 3), 0.04) << x << "," << y;
    }
  }
  EXPECT_LT(worst, 0.04);
}

// The coverage of a disc at the view's centre whose radius grows from 0.5 to 1.5 over the
// shutter (20 pixels a unit): each pixel's alpha against the fraction of the shutter that covers
// it (from t = rho - 0.5), within `meanError`; the total against the mean area, pi times the
// integral of (0.5 + t)^2 (3.403 units, 400 pixels each), within `areaError`; the pixel at
// rho = 1, covered from t = 0.5, within `halfError` of 0.5.
void expectGrowingDiscCoverage(const image::RenderedImage& im, double meanError, double areaError, double halfError) {
  ASSERT_EQ(im.width, 160);
  double error = 0, total = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const double rho = std::hypot(-4 + (x + 0.5) / 20.0, 2 - (y + 0.5) / 20.0);
      error += std::fabs(pixel(im, x, y, 3) - std::clamp(1.5 - rho, 0.0, 1.0));
      total += pixel(im, x, y, 3);
    }
  EXPECT_LT(error / (160 * 80), meanError);
  EXPECT_NEAR(total / 400, 3.14159 * (1.5 * 1.5 * 1.5 - 0.5 * 0.5 * 0.5) / 3, areaError);
  EXPECT_NEAR(pixel(im, 80 + 20, 40, 3), 0.5, halfError);
}

// A sphere whose radius grows from 0.5 to 1.5 over the shutter covers a point at distance rho
// from its centre for the part of the shutter after r(t) = 0.5 + t passes rho.
TEST(MotionBlur, DeformingSphereCoverageFollowsItsRadius) {
  std::vector<std::string> messages;
  auto im = renderOne(view("Shutter 0 1\n", "MotionBegin [0 1]\nSphere 0.5 -0.5 0.5 360\nSphere 1.5 -1.5 1.5 360\nMotionEnd\n"),
                      {}, &messages);
  EXPECT_TRUE(messages.empty()) << ::testing::PrintToString(messages);
  expectGrowingDiscCoverage(im, 0.004, 0.02, 0.05);
}

// A Blobby's iso-surface changes its topology as it deforms: its first sample's mesh is carried
// along by the blobs' motion. A lone blob growing from iso-radius 0.5 to 1.5 covers what the
// growing sphere above does.
TEST(MotionBlur, DeformingBlobbyCoverageFollowsItsBlobs) {
  auto blob = [](float scale) {
    const std::string k = std::to_string(scale);
    return "Blobby 1 [1001 0] [" + k + " 0 0 0 0 " + k + " 0 0 0 0 " + k + " 0 0 0 0 1] [\"\"]\n";
  };
  std::vector<std::string> messages;
  auto im = renderOne(view("Shutter 0 1\n", "MotionBegin [0 1]\n" + blob(1) + blob(3) + "MotionEnd\n"), {}, &messages);
  EXPECT_TRUE(messages.empty()) << ::testing::PrintToString(messages);
  expectGrowingDiscCoverage(im, 0.006, 0.05, 0.06);
}

// Every quadric blurs as its arguments change, with no warning, and the blur lies between the
// first and the last sample.
// The image's coverage: its alpha summed over every pixel.
double alphaSum(const image::RenderedImage& im) {
  double sum = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) sum += pixel(im, x, y, 3);
  return sum;
}

// A deforming primitive `first` -> `last` blurs between the two (its coverage a tenth of the
// way in from each), with no message.
void expectBlursBetween(const std::string& first, const std::string& last, const std::string& attributes = "") {
  std::vector<std::string> messages;
  auto blurred =
      renderOne(view("Shutter 0 1\n", attributes + "MotionBegin [0 1]\n" + first + "\n" + last + "\nMotionEnd\n"), {}, &messages);
  auto small = renderOne(view("", attributes + first + "\n")), large = renderOne(view("", attributes + last + "\n"));
  ASSERT_EQ(blurred.width, 160) << first;
  EXPECT_TRUE(messages.empty()) << first << ": " << ::testing::PrintToString(messages);
  const double a = alphaSum(small), b = alphaSum(blurred), c = alphaSum(large);
  EXPECT_GT(b, a + 0.1 * (c - a)) << first;
  EXPECT_LT(b, c - 0.1 * (c - a)) << first;
}

TEST(MotionBlur, EveryQuadricDeforms) {
  const char* pairs[][2] = {
      {"Sphere 0.5 -0.5 0.5 360", "Sphere 1.5 -1.5 1.5 360"},
      {"Disk 0 0.5 360", "Disk 0 1.5 360"},
      {"Cone 1 0.5 360", "Cone 1 1.5 360"},
      {"Cylinder 0.5 -1 1 360", "Cylinder 1.5 -1 1 360"},
      {"Paraboloid 0.5 0 1 360", "Paraboloid 1.5 0 1 360"},
      {"Hyperboloid [0.5 0 -1] [0.5 0 1] 360", "Hyperboloid [1.5 0 -1] [1.5 0 1] 360"},
      {"Torus 0.5 0.2 0 360 360", "Torus 1.3 0.2 0 360 360"},
  };
  // Seen from the side for the surfaces of revolution open at the ends.
  for (const auto& [first, last] : pairs) expectBlursBetween(first, last, "Rotate -60 1 0 0\n");
}

// Surfaces cut into grids by their size on the image, growing threefold over the shutter:
// every sample is cut as the first is (its later sizes would cut finer grids), so they blur
// rather than render their first sample; displaced ones too.
TEST(MotionBlur, SurfacesCutByTheirSizeOnScreenDeformAsTheyGrow) {
  const std::string displaced = "Attribute \"displacementbound\" \"sphere\" [0.1]\nDisplacement \"bumpy\"\n";
  const char* pairs[][2] = {
      {"Patch \"bilinear\" \"P\" [-0.5 -0.5 0 0.5 -0.5 0 -0.5 0.5 0 0.5 0.5 0]",
       "Patch \"bilinear\" \"P\" [-1.5 -1.5 0 1.5 -1.5 0 -1.5 1.5 0 1.5 1.5 0.5]"},
      {"NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"P\" [-0.5 -0.5 0 0.5 -0.5 0 -0.5 0.5 0 0.5 0.5 0]",
       "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"P\" [-1.5 -1.5 0 1.5 -1.5 0 -1.5 1.5 0 1.5 1.5 0.5]"},
  };
  for (const auto& [first, last] : pairs) expectBlursBetween(first, last);
  for (const auto& [first, last] : pairs) expectBlursBetween(first, last, displaced);
  expectBlursBetween("Polygon \"P\" [-0.5 -0.5 0 0.5 -0.5 0 0.5 0.5 0 -0.5 0.5 0]",
                     "Polygon \"P\" [-1.5 -1.5 0 1.5 -1.5 0 1.5 1.5 0 -1.5 1.5 0]", displaced);
  expectBlursBetween("Sphere 0.5 -0.5 0.5 360", "Sphere 1.5 -1.5 1.5 360", displaced);
}

// Two merged blobs that grow and part over the shutter: every sample's iso-surface has a
// topology of its own, and the first sample's mesh, carried by the blobs (and displaced at each
// sample when a displacement shader moves it), blurs between the two.
TEST(MotionBlur, PartingBlobsBlurDisplacedOrNot) {
  auto blobs = [](float scale, float apart) {
    const std::string k = std::to_string(scale);
    auto matrix = [&](float x) { return k + " 0 0 0 0 " + k + " 0 0 0 0 " + k + " 0 " + std::to_string(x) + " 0 0 1 "; };
    return "Blobby 2 [1001 0 1001 16 0 2 0 1] [" + matrix(-apart) + matrix(apart) + "] [\"\"]";
  };
  expectBlursBetween(blobs(1, 0.3f), blobs(2, 1.5f));
  expectBlursBetween(blobs(1, 0.3f), blobs(2, 1.5f), "Attribute \"displacementbound\" \"sphere\" [0.1]\nDisplacement \"bumpy\"\n");
}

// Each kind of primitive, deformed 4 units to the right over the shutter, blurs as the same
// primitive under the same motion as a transform, and warns of nothing.
TEST(MotionBlur, EveryPrimitiveKindDeformsAsTheSameMotionAsATransform) {
  auto xs = [](std::initializer_list<std::array<float, 3>> points, float dx) {
    std::string out;
    for (const auto& p : points) out += " " + std::to_string(p[0] + dx) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
    return out;
  };
  const std::initializer_list<std::array<float, 3>> square = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
  const std::initializer_list<std::array<float, 3>> cube = {{-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f},
                                                            {-0.5f, 0.5f, -0.5f},  {-0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, 0.5f},
                                                            {0.5f, 0.5f, 0.5f},    {-0.5f, 0.5f, 0.5f}};
  const struct {
    const char* name;
    std::function<std::string(float)> at;  // the primitive moved dx along x
  } kinds[] = {
      {"Points", [&](float dx) { return "Points \"P\" [" + xs({{0, 0, 0}, {0, 0.6f, 0}}, dx) + "] \"constantwidth\" [0.5]\n"; }},
      {"Curves", [&](float dx) {
         return "Curves \"linear\" [2] \"nonperiodic\" \"P\" [" + xs({{0, -0.8f, 0}, {0, 0.8f, 0}}, dx) + "] \"constantwidth\" [0.4]\n";
       }},
      {"SubdivisionMesh", [&](float dx) {
         return "SubdivisionMesh \"catmull-clark\" [4 4 4 4 4 4] [0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7] [] [] [] [] "
                "\"P\" [" + xs(cube, dx) + "]\n";
       }},
      {"Polygon", [&](float dx) { return "Polygon \"P\" [" + xs(square, dx) + "]\n"; }},
      {"Blobby", [&](float dx) {  // two blobs merged, moved by their matrices
         return "Blobby 2 [1001 0 1001 16 0 2 0 1] [1 0 0 0 0 1 0 0 0 0 1 0 " + xs({{0, -0.3f, 0}}, dx) +
                " 1 1 0 0 0 0 1 0 0 0 0 1 0 " + xs({{0, 0.3f, 0}}, dx) + " 1] [\"\"]\n";
       }},
      {"Patch", [&](float dx) {
         return "Patch \"bilinear\" \"P\" [" + xs({{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0}, {0.5f, 0.5f, 0}}, dx) + "]\n";
       }},
      {"NuPatch", [&](float dx) {
         return "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"P\" [" +
                xs({{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0}, {0.5f, 0.5f, 0}}, dx) + "]\n";
       }},
  };
  for (const auto& kind : kinds) {
    std::vector<std::string> messages;
    auto deformed = renderOne(view("Shutter 0 1\n", "MotionBegin [0 1]\n" + kind.at(-2) + kind.at(2) + "MotionEnd\n"), {}, &messages);
    auto moved = renderOne(view("Shutter 0 1\n", "MotionBegin [0 1]\nTranslate 0 0 0\nTranslate 4 0 0\nMotionEnd\n" + kind.at(-2)));
    auto still = renderOne(view("", kind.at(-2)));
    ASSERT_EQ(deformed.width, 160) << kind.name;
    EXPECT_TRUE(messages.empty()) << kind.name << ": " << ::testing::PrintToString(messages);
    double worst = 0, difference = 0;
    for (int y = 0; y < 80; ++y)
      for (int x = 0; x < 160; ++x) {
        worst = std::max(worst, double(std::fabs(pixel(deformed, x, y, 3) - pixel(moved, x, y, 3))));
        difference += std::fabs(pixel(deformed, x, y, 3) - pixel(still, x, y, 3));
      }
    EXPECT_LT(worst, 0.04) << kind.name;
    EXPECT_GT(difference, 100) << kind.name << " did not blur";
  }
}

TEST(MotionBlur, ShutterSubrangeAndUnevenTimes) {
  // Motion over [0, 2] seen through a shutter of [0, 1]: the sphere only gets half way.
  auto im = renderOne(view("Shutter 0 1\n",
                           "MotionBegin [0 1 2]\nTranslate -2 0 0\nTranslate 0 0 0\nTranslate 2 0 0\nMotionEnd\n"
                           "Sphere 1 -1 1 360\n"));
  double total = 0, right = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 160; ++x) {
      total += pixel(im, x, y, 3);
      if (x >= 100) right += pixel(im, x, y, 3);  // x > 1: never reached before t = 1
    }
  EXPECT_NEAR(total / 400.0, 3.14159, 0.03);  // pi r^2 in pixels (400 a unit area), / 400
  EXPECT_LT(right, 0.5);
}

TEST(MotionBlur, MovingCameraEqualsTheOppositeObjectMotion) {
  auto object = renderOne(view("Shutter 0 1\n",
                               "MotionBegin [0 1]\nTranslate -2 0 0\nTranslate 2 0 0\nMotionEnd\nSphere 1 -1 1 360\n"));
  std::string cameraMoves = "Format 160 80 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nShutter 0 1\n"
                            "Projection \"orthographic\"\nScreenWindow -4 4 -2 2\n"
                            "MotionBegin [0 1]\nTranslate 2 0 5\nTranslate -2 0 5\nMotionEnd\n"
                            "WorldBegin\nSurface \"constant\"\nSphere 1 -1 1 360\nWorldEnd\n";
  auto camera = renderOne(cameraMoves);
  ASSERT_EQ(camera.width, 160);
  Comparison a = compareSweep(object), b = compareSweep(camera);
  EXPECT_LT(b.meanError, 0.004);
  EXPECT_NEAR(a.total, b.total, 0.005 * a.total);
}

TEST(MotionBlur, MovingInstance) {
  auto im = renderOne(view("Shutter 0 1\n",
                           "ObjectBegin 1\nSphere 1 -1 1 360\nObjectEnd\n"
                           "MotionBegin [0 1]\nTranslate -2 0 0\nTranslate 2 0 0\nMotionEnd\nObjectInstance 1\n"));
  ASSERT_EQ(im.width, 160);
  EXPECT_LT(compareSweep(im).meanError, 0.004);
}

}  // namespace
}  // namespace ribfarm::render
