// An undisplaced SubdivisionMesh is drawn on its limit surface: a Catmull-Clark cube's
// silhouette, row by row, against the silhouette of its limit surface evaluated exactly
// (Embree's limit evaluation, rtcInterpolate) at a dense grid of points on every face.
#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "renderer/geometry/Shape.h"
#include "renderer/geometry/SubdivisionSurface.h"
#include "renderer/geometry/VectorTransforms.h"
#include "tests/support/render/ImageChecks.h"
#include "tests/support/render/ParsedRequest.h"

namespace ribfarm::render {
namespace {

using core::Vec3f;

constexpr int kRes = 400;  // over the screen window [-2, 2]^2: 100 pixels a unit
const std::string kCube = "SubdivisionMesh \"catmull-clark\" [4 4 4 4 4 4] [0 2 3 1  4 5 7 6  0 4 6 2  1 3 7 5  0 1 5 4  2 6 7 3] "
                          "[] [] [] [] \"P\" [-1 -1 -1  1 -1 -1  -1 1 -1  1 1 -1  -1 -1 1  1 -1 1  -1 1 1  1 1 1]";

image::RenderedImage render(const std::string& turn, const std::string& options = "") {
  return testing::renderOne("Format 400 400 1\nProjection \"orthographic\"\nScreenWindow -2 2 -2 2\nPixelSamples 4 4\n"
                            "PixelFilter \"box\" 1 1\n" + options + "Translate 0 0 5\nWorldBegin\nSurface \"constant\"\n" + turn +
                            kCube + "\nWorldEnd\n");
}

// The limit surface's extent in x along each pixel row's centre line, placed by `toWorld`
// (the camera looks down +z; world y up): rows it does not reach are [inf, -inf].
std::vector<std::pair<float, float>> limitRows(const state::Matrix4& toWorld) {
  const rib::Request request = testing::parseRequest(kCube + "\n");
  auto shape = geometry::makeSubdivisionMesh(request, {}, [](const rib::Diagnostic& d) { ADD_FAILURE() << d.format(); }, nullptr);
  auto& surface = dynamic_cast<geometry::SubdivisionSurface&>(*shape);
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = rtcNewScene(device);
  EXPECT_NE(surface.attach(device, scene, toWorld), RTC_INVALID_GEOMETRY_ID);
  rtcCommitScene(scene);
  // On each face a grid of limit points; where two neighbours along a grid line lie either side
  // of a row's centre line, the surface crosses it between them, at the interpolated x.
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<std::pair<float, float>> rows(kRes, {inf, -inf});
  const int n = 400;
  std::vector<Vec3f> grid(size_t(n + 1) * (n + 1));
  auto cross = [&](Vec3f a, Vec3f b) {
    const float ra = (2 - a.y) / 4 * kRes - 0.5f, rb = (2 - b.y) / 4 * kRes - 0.5f;
    for (int r = int(std::ceil(std::min(ra, rb))); r <= int(std::floor(std::max(ra, rb))) && ra != rb; ++r) {
      if (r < 0 || r >= kRes) continue;
      const float x = a.x + (b.x - a.x) * (float(r) - ra) / (rb - ra);
      rows[size_t(r)].first = std::min(rows[size_t(r)].first, x);
      rows[size_t(r)].second = std::max(rows[size_t(r)].second, x);
    }
  };
  for (unsigned face = 0; face < 6; ++face) {
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        Vec3f dPdu, dPdv;
        surface.limit(face, float(i) / n, float(j) / n, grid[size_t(i) * (n + 1) + size_t(j)], dPdu, dPdv);
      }
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j < n; ++j) {
        cross(grid[size_t(i) * (n + 1) + size_t(j)], grid[size_t(i) * (n + 1) + size_t(j + 1)]);
        cross(grid[size_t(j) * (n + 1) + size_t(i)], grid[size_t(j + 1) * (n + 1) + size_t(i)]);
      }
  }
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return rows;
}

// The largest difference, in pixels, between a row's covered width and the limit surface's
// width along it, over the rows the limit reaches (but its top and bottom three, where the
// width changes fastest within the row).
double worstRow(const image::RenderedImage& im, const std::vector<std::pair<float, float>>& limit) {
  std::vector<int> reached;
  for (int r = 0; r < kRes; ++r)
    if (limit[size_t(r)].second > limit[size_t(r)].first) reached.push_back(r);
  double worst = 0;
  for (size_t k = 3; k + 3 < reached.size(); ++k) {
    const int r = reached[k];
    double covered = 0;
    for (int x = 0; x < kRes; ++x) covered += testing::pixel(im, x, r, 3);
    worst = std::max(worst, std::fabs(covered - (limit[size_t(r)].second - limit[size_t(r)].first) * kRes / 4));
  }
  return worst;
}

TEST(SubdivisionSilhouette, ACubeIsDrawnOnItsLimitSurface) {
  struct View {
    const char* name;
    std::string turn;
    state::Matrix4 toWorld;
  };
  for (const View& v : {View{"face on", "", state::Matrix4()},
                        View{"turned", "Rotate 35 1 0 0\nRotate 40 0 1 0\n",
                             state::rotateMatrix(40, 0, 1, 0) * state::rotateMatrix(35, 1, 0, 0)}}) {
    const double worst = worstRow(render(v.turn), limitRows(v.toWorld));
    std::printf("[  LIMIT   ] %s: widest row difference %.2f pixels\n", v.name, worst);
    EXPECT_LT(worst, 1.0) << v.name;
  }
}

TEST(SubdivisionSilhouette, ThreadsAndBucketSizesGiveIdenticalPixels) {
  const auto reference = testing::expectSameForAnyThreadsAndBuckets(
      "Format 64 64 1\nProjection \"perspective\" \"fov\" 40\nTranslate 0 0 5\nWorldBegin\n"
      "Rotate 35 1 0 0\nRotate 40 0 1 0\n" + kCube + "\nWorldEnd\n");
  EXPECT_TRUE(testing::allFinite(reference));
}

}  // namespace
}  // namespace ribfarm::render
