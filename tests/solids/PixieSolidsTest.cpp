// Blobby and CSG beside Pixie 2.2.6 (skipped where ../shared has no Pixie). Pixie renders
// neither: it skips Blobby ("Blobby primitive is not implemented") and renders a solid's
// primitives as they are ("CSG is not currently supported"). So Pixie renders the analytic
// iso-surface of our Blobby: a sphere of half its radius for a lone blob, a capsule for a
// segment, and for two blended blobs their surface of revolution, its profile solved from the
// field (1 - r^2)^3 = 27/64 here by bisection, as a fine polygon mesh with the field's normals;
// and the CSG union, which is the primitives as they are, for our union. PSNR over RGBA
// (image::peakSignalToNoise); the floors are a few dB under what was measured (printed).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <optional>

#include "renderer/image/ImageDifference.h"
#include "tests/support/PixiePeer.h"
#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::render::solids {
namespace {

namespace fs = std::filesystem;

std::optional<image::RenderedImage> readRgba(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in || in->spec().nchannels != 4) return std::nullopt;
  image::RenderedImage im;
  im.width = im.fullWidth = in->spec().width;
  im.height = im.fullHeight = in->spec().height;
  im.rgba.resize(size_t(im.width) * size_t(im.height) * 4);
  if (!in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, im.rgba.data())) return std::nullopt;
  return im;
}

class PixieSolids : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / "pixie-solids" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
    pixie_ = test::PixiePeer::find(dir_);
    if (!pixie_) GTEST_SKIP() << "no Pixie under " RIBFARM_SHARED_DIR "/peers";
  }

  // PSNR of our render of `world` against Pixie's render of `pixieWorld`, under one camera.
  double compare(const std::string& world, const std::string& pixieWorld) {
    auto scene = [](const std::string& w) {
      return "Format 160 120 1\nPixelSamples 4 4\nQuantize \"rgba\" 0 0 0 0\nProjection \"perspective\" \"fov\" 40\n"
             "Display \"pixie.tif\" \"file\" \"rgba\"\nTranslate 0 0 4\nRotate -20 1 0 0\nWorldBegin\n"
             "LightSource \"ambientlight\" 1 \"intensity\" 0.2\n"
             "LightSource \"distantlight\" 2 \"from\" [1 2 -2] \"to\" [0 0 0] \"intensity\" 0.9\n"
             "Surface \"plastic\"\n" + w + "WorldEnd\n";
    };
    std::ofstream(dir_ / "scene.rib") << scene(pixieWorld);
    fs::remove(dir_ / "pixie.tif");
    auto [status, output] = pixie_->render(dir_ / "scene.rib");
    EXPECT_EQ(status, 0) << output;
    auto theirs = readRgba(dir_ / "pixie.tif");
    if (!theirs) {
      ADD_FAILURE() << "Pixie wrote no pixie.tif: " << output;
      return 0;
    }
    const double db = image::peakSignalToNoise(testing::renderOne(scene(world)), *theirs);
    std::printf("[   PSNR   ] %s: %.1f dB against Pixie\n", ::testing::UnitTest::GetInstance()->current_test_info()->name(), db);
    return db;
  }

  fs::path dir_;
  std::optional<test::PixiePeer> pixie_;
};

TEST_F(PixieSolids, LoneBlobIsPixiesSphereOfHalfItsSize) {
  // Measured 45.5 dB: the tessellation's silhouette and its interpolated normals.
  EXPECT_GT(compare("Blobby 1 [1001 0] [2 0 0 0 0 2 0 0 0 0 2 0 0 0 0 1] [\"\"]\n", "Sphere 1 -1 1 360\n"), 42);
}

TEST_F(PixieSolids, SegmentBlobIsPixiesCapsule) {
  // Ends at x = -/+0.5, radius 1: a capsule of radius 0.5 (a cylinder along x capped by spheres).
  const std::string capsule = "AttributeBegin\nRotate 90 0 1 0\nCylinder 0.5 -0.5 0.5 360\nAttributeEnd\n"
                              "AttributeBegin\nTranslate -0.5 0 0\nSphere 0.5 -0.5 0.5 360\nAttributeEnd\n"
                              "AttributeBegin\nTranslate 0.5 0 0\nSphere 0.5 -0.5 0.5 360\nAttributeEnd\n";
  // Measured 46.1 dB.
  EXPECT_GT(compare("Blobby 1 [1002 0] [-0.5 0 0 0.5 0 0 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]\n", capsule), 43);
}

// The surface where two unit blobs at x = -/+0.6, added, reach 27/64: about the x axis, its
// radius at each x solved by bisection (the field falls with the radius), as quads between
// rings and fans at the two tips, each vertex's normal the field's gradient.
std::string blendedPairMesh() {
  constexpr double kT = 27.0 / 64, kPi = std::numbers::pi;
  const double centres[2] = {-0.6, 0.6};
  auto field = [&](double x, double rho) {
    double f = 0;
    for (double c : centres)
      if (double r2 = (x - c) * (x - c) + rho * rho; r2 < 1) f += std::pow(1 - r2, 3);
    return f;
  };
  auto radius = [&](double x) {
    double lo = 0, hi = 1;
    if (field(x, 0) <= kT) return 0.0;
    for (int k = 0; k < 60; ++k) (field(x, (lo + hi) / 2) > kT ? lo : hi) = (lo + hi) / 2;
    return lo;
  };
  const int rings = 240, around = 160;
  const double tip = 1.1;  // where a lone blob's own field reaches 27/64 on the axis
  std::string P = "\"P\" [", N = "\"N\" [", nverts = "[", verts = "[";
  auto vertex = [&](double x, double rho, double theta) {
    double gx = 0, grho = 0;
    for (double c : centres)
      if (double r2 = (x - c) * (x - c) + rho * rho; r2 < 1) gx += (1 - r2) * (1 - r2) * (x - c), grho += (1 - r2) * (1 - r2) * rho;
    const double n = std::hypot(gx, grho) > 0 ? std::hypot(gx, grho) : 1;
    P += std::to_string(x) + " " + std::to_string(rho * std::cos(theta)) + " " + std::to_string(rho * std::sin(theta)) + " ";
    N += std::to_string(gx / n) + " " + std::to_string(grho / n * std::cos(theta)) + " " + std::to_string(grho / n * std::sin(theta)) + " ";
  };
  vertex(-tip, 0, 0);  // vertex 0: the left tip; ring k (1..rings-1) from 1 + (k-1) around
  for (int k = 1; k < rings; ++k) {
    const double x = -tip * std::cos(kPi * k / rings);
    const double rho = radius(x);
    for (int j = 0; j < around; ++j) vertex(x, rho, 2 * kPi * j / around);
  }
  vertex(tip, 0, 0);
  const int last = 1 + (rings - 1) * around;
  auto ring = [&](int k, int j) { return std::to_string(1 + (k - 1) * around + (j % around)) + " "; };
  for (int j = 0; j < around; ++j) nverts += "3 ", verts += "0 " + ring(1, j + 1) + ring(1, j);
  for (int k = 1; k + 1 < rings; ++k)
    for (int j = 0; j < around; ++j) nverts += "4 ", verts += ring(k, j) + ring(k, j + 1) + ring(k + 1, j + 1) + ring(k + 1, j);
  for (int j = 0; j < around; ++j) nverts += "3 ", verts += std::to_string(last) + " " + ring(rings - 1, j) + ring(rings - 1, j + 1);
  return "PointsPolygons " + nverts + "] " + verts + "] " + P + "] " + N + "]\n";
}

TEST_F(PixieSolids, BlendedPairIsPixiesSurfaceOfRevolution) {
  const std::string pair = "Blobby 2 [1001 0 1001 16 0 2 0 1] [1 0 0 0 0 1 0 0 0 0 1 0 -0.6 0 0 1 "
                           "1 0 0 0 0 1 0 0 0 0 1 0 0.6 0 0 1] [\"\"]\n";
  const std::string mesh = blendedPairMesh();
  // The mesh drawn by both renderers: what their differences alone cost (measured 47.2 dB).
  const double renderers = compare(mesh, mesh);
  // Measured 47.5 dB: as close to Pixie as the mesh itself is.
  const double blobby = compare(pair, mesh);
  EXPECT_GT(blobby, renderers - 2);
  EXPECT_GT(blobby, 44);
}

TEST_F(PixieSolids, UnionIsPixiesPrimitives) {
  const std::string spheres = "Sphere 0.8 -0.8 0.8 360\nTranslate 0.6 0.3 -0.4\nSphere 0.5 -0.5 0.5 360\n";
  const std::string csg = "SolidBegin \"union\"\nSolidBegin \"primitive\"\nSphere 0.8 -0.8 0.8 360\nSolidEnd\n"
                          "SolidBegin \"primitive\"\nTranslate 0.6 0.3 -0.4\nSphere 0.5 -0.5 0.5 360\nSolidEnd\nSolidEnd\n";
  // Measured 45.6-45.8 dB, as the plain spheres are (Pixie's edges and highlights).
  EXPECT_GT(compare(csg, spheres), 42);
}

}  // namespace
}  // namespace ribfarm::render::solids
