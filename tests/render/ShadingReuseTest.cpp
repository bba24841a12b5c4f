// Shading reuse on camera rays (renderer/render/ShadingCells.h): one shading per ShadingRate
// cell of a triangle, shared by the samples that hit it, against per-sample shading.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "renderer/image/ImageDifference.h"
#include "tests/support/render/ImageChecks.h"
#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::render {
namespace {

using testing::allFinite;
using testing::expectSameForAnyThreadsAndBuckets;
using testing::renderOne;

const std::string& kReuseOff = testing::kEverySampleShaded;

// A perspective camera 4 units from the origin looking down +z, `options` before the world;
// shading reuse on (the default) unless `options` says otherwise (kReuseOff).
std::string perspective(int res, const std::string& options, const std::string& world) {
  return "Format " + std::to_string(res) + " " + std::to_string(res) + " 1\nProjection \"perspective\" \"fov\" 40\n" +
         options + "Translate 0 0 4\nWorldBegin\nLightSource \"distantlight\" 1 \"from\" [1 2 -3] \"to\" [0 0 0]\n"
         "LightSource \"ambientlight\" 2 \"intensity\" 0.2\n" + world + "WorldEnd\n";
}

// A dome-shaped bicubic patch, smooth everywhere, facing the camera.
const std::string kDome =
    "Patch \"bicubic\" \"P\" [-1 -1 0 -0.3 -1 -0.6 0.3 -1 -0.6 1 -1 0 -1 -0.3 -0.6 -0.3 -0.3 -1.2 0.3 -0.3 -1.2 1 -0.3 -0.6 "
    "-1 0.3 -0.6 -0.3 0.3 -1.2 0.3 0.3 -1.2 1 0.3 -0.6 -1 1 0 -0.3 1 -0.6 0.3 1 -0.6 1 1 0]\n";
// A square across the whole view at z = 0.
const std::string kWall = "Polygon \"P\" [-3 -3 0 3 -3 0 3 3 0 -3 3 0]\n";

struct Rendered {
  image::RenderedImage pixels;
  RenderStats stats;
};

Rendered render(const std::string& rib, RenderSettings settings = {}) {
  auto frames = testing::scenes(rib);
  Rendered out;
  if (frames.empty()) return out;
  if (auto im = renderFrame(*frames.front(), settings, {}, &out.stats)) out.pixels = std::move(*im);
  return out;
}

// A surface shader in a fresh directory, and the searchpath option that finds it.
std::string shaderOption(const std::string& name, const std::string& source) {
  const std::string dir = ::testing::TempDir() + "/shading-reuse-" + name;
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + name + ".sl") << source;
  return "Option \"searchpath\" \"shader\" [\"" + dir + ":&\"]\n";
}

// Noise, random(), smooth and flat cells, an object instance and a transparent surface over
// others in one frame:
// the same pixels for any threads, buckets or crop window, all finite, with fewer shading
// points than samples.
TEST(ShadingReuse, SamePixelsForAnyThreadsBucketsAndCropWindows) {
  const std::string speckle = shaderOption("speckle", "surface speckle() { Oi = 1; Ci = Cs * (0.5 + 0.5 * random()); }\n");
  const std::string world =
      "AttributeBegin\nSurface \"marmol_azul\"\nShadingRate 2\nTranslate 0 0 1\n" + kWall + "AttributeEnd\n"
      "AttributeBegin\nSurface \"plastic\"\nOpacity [0.5 0.5 0.5]\nShadingInterpolation \"smooth\"\nShadingRate 3\n"
      "Scale 0.6 0.6 0.6\n" + kDome +
      "AttributeEnd\nAttributeBegin\nSurface \"speckle\"\nShadingRate 4\nTranslate 0.8 -0.8 -0.5\n"
      "Polygon \"P\" [0 0 0 0.5 0 0 0.5 0.5 0 0 0.5 0]\nAttributeEnd\n"
      "ObjectBegin 7\nSphere 0.3 -0.3 0.3 360\nObjectEnd\nAttributeBegin\nSurface \"plastic\"\nShadingRate 2\n"
      "Translate -0.8 0.8 -0.5\nRotate 60 1 1 0\nObjectInstance 7\nAttributeEnd\n";
  const std::string rib = perspective(48, speckle + "PixelSamples 3 3\n", world);
  const image::RenderedImage reference = expectSameForAnyThreadsAndBuckets(rib);
  EXPECT_TRUE(allFinite(reference));
  for (const auto& crop : {std::array<float, 4>{0, 0.5f, 0, 1}, std::array<float, 4>{0.5f, 1, 0, 1}}) {
    RenderSettings s;
    s.crop = crop;
    s.bucketSize = 5;
    const image::RenderedImage part = renderOne(rib, s);
    for (int y = part.y0; y < part.y0 + part.height; ++y)
      for (int x = part.x0; x < part.x0 + part.width; ++x)
        for (int c = 0; c < 4; ++c)
          ASSERT_EQ(testing::pixel(part, x, y, c), testing::pixel(reference, x, y, c)) << x << ", " << y;
  }
  const Rendered on = render(rib), off = render(perspective(48, speckle + "PixelSamples 3 3\n" + kReuseOff, world));
  EXPECT_LT(on.stats.shadingPoints * 3, off.stats.shadingPoints);
  EXPECT_NE(on.pixels.rgba, off.pixels.rgba);
}

// A wall filling the view, 4 x 4 samples a pixel with a one-pixel box filter (no samples
// past the image): per-sample shading shades every sample; reuse one cell of ShadingRate
// pixels each, and again those on the edges between its four buckets (32 pixels), which both
// neighbours shade; on both walls where the nearer lets light through, and on the wall as an
// object instance. A sphere (a quadric)
// shares its cells too: at least a quarter of the
// factor a wall gets (16 samples a pixel times the rate), as the cells on its rim, whose rays
// miss it, are split into quarters until their rays hit it.
TEST(ShadingReuse, ShadesOncePerShadingRateArea) {
  const std::string filter = "PixelSamples 4 4\nPixelFilter \"box\" 1 1\n";
  const uint64_t samples = 64 * 64 * 16;
  const Rendered off = render(perspective(64, filter + kReuseOff, "Surface \"plastic\"\n" + kWall));
  EXPECT_EQ(off.stats.shadingPoints, samples);
  RenderSettings buckets;
  buckets.bucketSize = 32;
  for (int side : {1, 2, 4}) {
    const std::string rate = "ShadingRate " + std::to_string(side * side) + "\n";
    const Rendered on = render(perspective(64, filter, rate + "Surface \"plastic\"\n" + kWall), buckets);
    const uint64_t cells = uint64_t(64 / side) * uint64_t(64 / side), shared = 2 * uint64_t(64 / side);
    EXPECT_GE(on.stats.shadingPoints, cells) << rate;
    EXPECT_LE(on.stats.shadingPoints, cells + shared) << rate;
    EXPECT_EQ(on.stats.cameraRays, off.stats.cameraRays);
    // Behind a transparent wall, a second: each cell shaded once on each wall.
    const std::string glass = "AttributeBegin\nOpacity [0.5 0.5 0.5]\nTranslate 0 0 -1\n" + kWall + "AttributeEnd\n";
    const Rendered layered = render(perspective(64, filter, rate + "Surface \"plastic\"\n" + glass + kWall), buckets);
    EXPECT_GE(layered.stats.shadingPoints, 2 * cells) << rate;
    EXPECT_LE(layered.stats.shadingPoints, 2 * (cells + shared)) << rate;
    // The wall as an object instance, turned round (its normals in the instance's space).
    const std::string instanced = "ObjectBegin 1\n" + kWall + "ObjectEnd\nSurface \"plastic\"\nRotate 180 0 1 0\nObjectInstance 1\n";
    const Rendered placed = render(perspective(64, filter, rate + instanced), buckets);
    EXPECT_GE(placed.stats.shadingPoints, cells) << rate;
    EXPECT_LE(placed.stats.shadingPoints, cells + shared) << rate;
    const std::string sphere = "Surface \"plastic\"\nSphere 1 -1 1 360\n";
    const Rendered ball = render(perspective(64, filter, rate + sphere), buckets);
    const Rendered ballOff = render(perspective(64, filter + kReuseOff, rate + sphere), buckets);
    EXPECT_LT(ball.stats.shadingPoints * uint64_t(side * side) * 4, ballOff.stats.shadingPoints) << rate;
  }
}

// A lit smooth dome, 4 x 4 samples: at ShadingRate 1 the reused picture stays within a small
// error of per-sample shading; at ShadingRate 4 (cells of 2 x 2 pixels) "smooth" is closer to it
// than "constant".
TEST(ShadingReuse, SmoothSurfaceStaysCloseToPerSampleShading) {
  const std::string world = "Surface \"plastic\"\nColor [0.9 0.6 0.3]\n" + kDome;
  const std::string options = "PixelSamples 4 4\n";
  const Rendered off = render(perspective(64, options + kReuseOff, world));
  for (float rate : {1.f, 4.f}) {
    const std::string rated = "ShadingRate " + std::to_string(rate) + "\n" + world;
    const Rendered flat = render(perspective(64, options, rated));
    const Rendered smooth = render(perspective(64, options, "ShadingInterpolation \"smooth\"\n" + rated));
    EXPECT_TRUE(allFinite(flat.pixels));
    EXPECT_TRUE(allFinite(smooth.pixels));
    const double flatError = image::colourRootMeanSquareError(flat.pixels, off.pixels);
    const double smoothError = image::colourRootMeanSquareError(smooth.pixels, off.pixels);
    std::printf("ShadingRate %g: RMSE constant %.5f, smooth %.5f; largest difference constant %.4f, smooth %.4f\n", rate,
                flatError, smoothError, image::colourMaxDifference(flat.pixels, off.pixels),
                image::colourMaxDifference(smooth.pixels, off.pixels));
    EXPECT_GT(flatError, 0);
    EXPECT_LT(flatError, rate == 1 ? 0.002 : 0.01) << "ShadingRate " << rate;
    if (rate > 1) EXPECT_LT(smoothError, flatError);
    EXPECT_LT(image::colourMaxDifference(smooth.pixels, off.pixels), 0.1) << "ShadingRate " << rate;
    EXPECT_LT(smooth.stats.shadingPoints * 4, off.stats.shadingPoints) << "ShadingRate " << rate;
  }
}

// "constant" cells are flat: at ShadingRate 16 (4 x 4 pixel cells) a gradient in s has far
// fewer distinct colours than with every sample shaded.
TEST(ShadingReuse, ConstantInterpolationIsFlatPerCell) {
  const std::string gradient = shaderOption("gradient", "surface gradient() { Oi = 1; Ci = color(s, t, 0); }\n");
  const std::string options = gradient + "PixelSamples 2 2\nPixelFilter \"box\" 1 1\n";
  const std::string world = "ShadingRate 16\nSurface \"gradient\"\n" + kWall;
  auto distinct = [](const image::RenderedImage& im) {
    std::set<float> values;
    for (size_t i = 0; i < im.rgba.size(); i += 4) values.insert(im.rgba[i]);
    return values.size();
  };
  const size_t flat = distinct(render(perspective(64, options, world)).pixels);
  const size_t perSample = distinct(render(perspective(64, options + kReuseOff, world)).pixels);
  EXPECT_GT(perSample, 60u);
  EXPECT_LT(flat * 4, perSample);
}

// Reuse off, one sample per ShadingRate area (rate 1, one sample a pixel), and frames with
// motion blur shade every sample: the same pixels and shading points as reuse off.
TEST(ShadingReuse, OffOrOneSamplePerCellOrMotionShadesEverySample) {
  const std::string world = "Surface \"marmol_azul\"\n" + kWall;
  const Rendered off = render(perspective(32, "PixelSamples 1 1\n" + kReuseOff, world));
  const Rendered one = render(perspective(32, "PixelSamples 1 1\n", world));
  EXPECT_EQ(one.pixels.rgba, off.pixels.rgba);
  EXPECT_EQ(one.stats.shadingPoints, off.stats.shadingPoints);
  const Rendered fine = render(perspective(32, "PixelSamples 2 2\n", "ShadingRate 0.25\n" + world));
  const Rendered fineOff = render(perspective(32, "PixelSamples 2 2\n" + kReuseOff, "ShadingRate 0.25\n" + world));
  EXPECT_EQ(fine.pixels.rgba, fineOff.pixels.rgba);
  const std::string moving = "Shutter 0 1\nPixelSamples 2 2\n";
  const std::string movingWorld = "Surface \"marmol_azul\"\nMotionBegin [0 1]\nTranslate 0 0 0\nTranslate 0.2 0 0\nMotionEnd\n" + kWall;
  const Rendered blurred = render(perspective(32, moving, movingWorld));
  const Rendered blurredOff = render(perspective(32, moving + kReuseOff, movingWorld));
  EXPECT_EQ(blurred.pixels.rgba, blurredOff.pixels.rgba);
  EXPECT_EQ(blurred.stats.shadingPoints, blurredOff.stats.shadingPoints);
}

// Surfaces seen edge on, degenerate triangles and huge shading rates give finite pixels.
TEST(ShadingReuse, GrazingAndDegenerateTrianglesStayFinite) {
  const std::string world = "ShadingRate 8\nShadingInterpolation \"smooth\"\nSurface \"plastic\"\n"
                            "Polygon \"P\" [-2 -0.5 -1 2 -0.5 -1 2 -0.5 30 -2 -0.5 30]\n"
                            "Polygon \"P\" [0 0 0 0 0 0 1 1 0]\n"
                            "Polygon \"P\" [-1 0 0 1 0 0 1 0.001 0]\n" + kDome;
  const Rendered on = render(perspective(40, "PixelSamples 3 3\n", world));
  EXPECT_TRUE(allFinite(on.pixels));
  EXPECT_GT(on.stats.shadingPoints, 0u);
  // Rates too large for cells (one infinite): cells of at most 32 x 32 pixels.
  for (const char* rate : {"1e30", "1e39"}) {
    const Rendered huge = render(perspective(40, "PixelSamples 3 3\n", std::string("ShadingRate ") + rate + "\n" + kDome));
    EXPECT_TRUE(allFinite(huge.pixels)) << rate;
    EXPECT_GT(huge.stats.shadingPoints, 0u) << rate;
  }
}

}  // namespace
}  // namespace ribfarm::render
