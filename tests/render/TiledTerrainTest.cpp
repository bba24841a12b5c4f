// bench_big_scene's two frames at small scale: a terrain of bumpy tiles as distinct
// PointsPolygons meshes, and the same tiles as instances of one ObjectBegin tile, render the
// same pixels, and the bumps show in the shading.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::render {
namespace {

using testing::pixel;
using testing::renderOne;

constexpr int kTiles = 4, kQuads = 12;  // tiles on a side, quads on a tile's side

float height(float x, float y) { return 0.05f * std::sin(7 * x) * std::cos(5 * y); }

// A unit tile's PointsPolygons with its corner at (x0, y0): heights from the tile's own
// coordinates, so every tile has the same shape wherever it lies.
std::string tile(float x0, float y0) {
  std::string nverts, verts, P;
  const int n = kQuads + 1;
  for (int j = 0; j < kQuads; ++j)
    for (int i = 0; i < kQuads; ++i) {
      const int a = j * n + i;
      nverts += "4 ";
      verts += std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + n + 1) + " " + std::to_string(a + n) + " ";
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = float(i) / kQuads, y = float(j) / kQuads;
      P += std::to_string(x0 + x) + " " + std::to_string(y0 + y) + " " + std::to_string(height(x, y)) + " ";
    }
  return "PointsPolygons [" + nverts + "] [" + verts + "] \"P\" [" + P + "]\n";
}

// Looking down -z at the tiles over [-2, 2]^2, lit obliquely so that the bumps shade.
std::string frame(const std::string& world) {
  return "Format 128 128 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nScreenWindow -2 2 -2 2\n"
         "Translate 0 0 5\nWorldBegin\n"
         "LightSource \"distantlight\" 1 \"from\" [-1 1 -2] \"to\" [0 0 0]\nSurface \"matte\" \"Ka\" 0 \"Kd\" 1\n" +
         world + "WorldEnd\n";
}

TEST(TiledTerrain, DistinctTilesAndInstancesOfOneTileRenderTheSame) {
  std::string distinct, instanced = "ObjectBegin 1\n" + tile(0, 0) + "ObjectEnd\n";
  for (int b = 0; b < kTiles; ++b)
    for (int a = 0; a < kTiles; ++a) {
      distinct += tile(float(a - 2), float(b - 2));
      instanced += "AttributeBegin\nTranslate " + std::to_string(a - 2) + " " + std::to_string(b - 2) +
                   " 0\nObjectInstance 1\nAttributeEnd\n";
    }
  const image::RenderedImage meshes = renderOne(frame(distinct)), instances = renderOne(frame(instanced));
  ASSERT_EQ(meshes.width, 128);
  ASSERT_EQ(instances.width, 128);
  double largest = 0, alpha = 0;
  float darkest = 1, brightest = 0;
  for (size_t i = 0; i < meshes.rgba.size(); ++i) largest = std::fmax(largest, std::fabs(meshes.rgba[i] - instances.rgba[i]));
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      alpha += pixel(meshes, x, y, 3);
      darkest = std::fmin(darkest, pixel(meshes, x, y, 0));
      brightest = std::fmax(brightest, pixel(meshes, x, y, 0));
    }
  // The tiles cover the whole screen window; instancing moves them exactly (within rounding).
  EXPECT_DOUBLE_EQ(alpha, 128.0 * 128.0);
  EXPECT_LT(largest, 1e-4);
  // Slopes facing the light and turned from it: the surface is not shaded flat.
  EXPECT_GT(brightest - darkest, 0.1f) << darkest << " .. " << brightest;
}

}  // namespace
}  // namespace ribfarm::render
