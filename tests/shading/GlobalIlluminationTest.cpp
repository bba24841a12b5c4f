// Indirect light in the Cornell box (scenes/cornell): the ceiling, which no direct light
// reaches, lit by the indirect light; the white floor reddened by the red wall and greened by
// the green one; the irradiance cache the same for any threads, buckets or crop, and the
// same read back from its file; and the options and attributes that are read but not
// honoured, named.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/support/CornellBox.h"
#include "tests/support/SharedFiles.h"
#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::render {
namespace {

using testing::pixel;
using testing::renderOne;

constexpr int kSize = 32;
const std::string kCached = "Attribute \"indirect\" \"maxerror\" [0.3]\nAttribute \"indirect\" \"nsamples\" [16]\n";
const std::string kDirectOnly = "Attribute \"trace\" \"maxdiffusedepth\" [0]\n";

image::RenderedImage box(const std::string& attributes, RenderSettings settings = {}, RenderStats* stats = nullptr,
                         const std::string& options = "") {
  auto frames = testing::scenes(test::cornellBox(RIBFARM_SOURCE_DIR, kSize, 1, options, attributes));
  if (frames.empty()) return {};
  auto image = renderFrame(*frames.front(), settings, [](const rib::Diagnostic&) {}, stats);
  return image ? *image : image::RenderedImage{};
}

// The mean of channel c over the pixels [x0, x0 + 3) x [y0, y0 + 2).
float patch(const image::RenderedImage& im, int x0, int y0, int c) {
  float sum = 0;
  for (int y = y0; y < y0 + 2; ++y)
    for (int x = x0; x < x0 + 3; ++x) sum += pixel(im, x, y, c);
  return sum / 6;
}

// Ceiling pixels far from the lamp (it covers columns 12-20 of rows 3-5), and floor pixels
// beside the red (left) and green (right) walls, in front of the sphere.
constexpr int kCeilingLeft = 4, kCeilingRight = 25, kCeilingRow = 0;
constexpr int kFloorLeft = 3, kFloorRight = 26, kFloorRow = 29;

TEST(GlobalIllumination, TheCeilingGetsIndirectLightOnly) {
  const image::RenderedImage direct = box(kDirectOnly), lit = box(kCached);
  ASSERT_EQ(lit.width, kSize);
  for (int x : {kCeilingLeft, kCeilingRight}) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(patch(direct, x, kCeilingRow, c), 0.f) << x << " " << c;
    EXPECT_GT(patch(lit, x, kCeilingRow, 1), 0.01f) << x;
  }
}

TEST(GlobalIllumination, TheWhiteFloorTakesTheColourOfTheWallBesideIt) {
  const image::RenderedImage direct = box(kDirectOnly), lit = box(kCached);
  auto redness = [](const image::RenderedImage& im, int x) {
    return patch(im, x, kFloorRow, 0) / patch(im, x, kFloorRow, 1);
  };
  // Direct light is white on both sides: the floor's own colour.
  EXPECT_NEAR(redness(direct, kFloorLeft) / redness(direct, kFloorRight), 1.f, 0.01f);
  EXPECT_GT(redness(lit, kFloorLeft), redness(lit, kFloorRight) * 1.04f);
  // And the indirect light adds to the direct.
  EXPECT_GT(patch(lit, kFloorLeft, kFloorRow, 0), patch(direct, kFloorLeft, kFloorRow, 0));
}

TEST(GlobalIllumination, TheCacheIsTheSameForAnyThreadsBucketsOrCrop) {
  RenderStats stats;
  RenderSettings one;
  one.threads = 1;
  one.bucketSize = 8;
  const image::RenderedImage a = box(kCached, one, &stats);
  EXPECT_GT(stats.irradianceRecords, 0u);
  RenderSettings two;
  two.threads = 2;
  two.bucketSize = 5;
  EXPECT_EQ(box(kCached, two).rgba, a.rgba);
  RenderSettings right = two;
  right.crop = std::array<float, 4>{0.5f, 1, 0, 1};
  const image::RenderedImage half = box(kCached, right);
  ASSERT_EQ(half.x0, kSize / 2);
  for (int y = 0; y < kSize; ++y)
    for (int x = kSize / 2; x < kSize; ++x)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(pixel(half, x, y, c), pixel(a, x, y, c)) << x << " " << y;
}

TEST(GlobalIllumination, AScenePaysForTheCacheOnlyWhenItGathersFromIt) {
  RenderStats stats;
  box(kDirectOnly, {}, &stats);  // gathers, without the cache
  EXPECT_EQ(stats.irradianceRecords, 0u);
  EXPECT_EQ(stats.prepassSeconds, 0);
  auto frames = testing::scenes("Format 4 4 1\nWorldBegin\nAttribute \"indirect\" \"maxerror\" [0.3]\nSurface \"matte\"\n"
                                "Translate 0 0 5\nSphere 1 -1 1 360\nWorldEnd\n");
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_TRUE(renderFrame(*frames.front(), {}, [](const rib::Diagnostic&) {}, &stats));
  EXPECT_EQ(stats.irradianceRecords, 0u);  // asks for the cache, but nothing gathers
}

TEST(GlobalIllumination, WhatIsReadButNotHonouredIsNamed) {
  std::vector<std::string> messages;
  const auto dir = std::filesystem::temp_directory_path() / ("gi-named-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string rib = test::cornellBox(
      RIBFARM_SOURCE_DIR, 4, 1, "Option \"radiosity\" \"steps\" [10]\nOption \"indirect\" \"savefile\" [\"" + (dir / "x.dat").string() + "\"]\n",
      "Attribute \"irradiance\" \"handle\" [\"" + (dir / "cache.dat").string() + "\"] \"filemode\" [\"wx\"]\n"
      "Attribute \"radiosity\" \"patchsize\" [0.5]\nAttribute \"indirect\" \"maxerror\" [0.2] \"gradients\" [0]\n");
  const image::RenderedImage im = renderOne(rib, {}, &messages);
  EXPECT_EQ(im.width, 4);
  auto times = [&](const std::string& text) {
    return std::count_if(messages.begin(), messages.end(), [&](const std::string& m) { return m.find(text) != std::string::npos; });
  };
  auto said = [&](const std::string& text) { return times(text) > 0; };
  EXPECT_TRUE(said("Option \"radiosity\" \"steps\" is read but not honoured: finite-element radiosity is not computed"));
  EXPECT_TRUE(said("Attribute \"radiosity\" \"patchsize\" is read but not honoured"));
  EXPECT_EQ(times("\"filemode\" \"wx\" is neither \"r\", \"w\" nor \"rw\""), 1);  // once, for every primitive
  EXPECT_FALSE(said("\"savefile\" is read but not honoured"));
  EXPECT_FALSE(said("\"handle\" is read but not honoured"));
  EXPECT_FALSE(said("\"maxerror\" is read but not honoured"));
  EXPECT_FALSE(said("\"gradients\" is read but not honoured"));
  // Both files were written, the handle's by its "w".
  EXPECT_TRUE(std::filesystem::exists(dir / "x.dat"));
  EXPECT_TRUE(std::filesystem::exists(dir / "cache.dat"));
  std::filesystem::remove_all(dir);
}

// A frame's cache saved to a file and read back (BMRT's savefile and seedfile, Pixie's
// handle with "w" then "r", and "rw" twice): the same pixels, bit for bit, with no gather
// made again; a damaged seed file is an error naming it, and the cache is computed as if it
// were not there.
TEST(GlobalIllumination, ACacheReadFromItsFileGivesTheSamePixels) {
  const auto dir = std::filesystem::temp_directory_path() / ("gi-file-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "cornell.irr").string();
  RenderStats computed, saved, seeded;
  const image::RenderedImage plain = box(kCached, {}, &computed);
  const image::RenderedImage a = box(kCached, {}, &saved, "Option \"indirect\" \"savefile\" [\"" + file + "\"]\n");
  EXPECT_EQ(a.rgba, plain.rgba);
  EXPECT_EQ(saved.irradianceRecords, computed.irradianceRecords);
  ASSERT_TRUE(std::filesystem::exists(file));
  RenderSettings two;
  two.threads = 2;
  two.bucketSize = 5;
  const image::RenderedImage b = box(kCached, two, &seeded, "Option \"indirect\" \"seedfile\" [\"" + file + "\"]\n");
  EXPECT_EQ(b.rgba, a.rgba);
  EXPECT_EQ(seeded.seededIrradianceRecords, saved.irradianceRecords);
  EXPECT_EQ(seeded.irradianceRecords, 0u);  // every gather of the pre-pass found its record

  const std::string handle = "Attribute \"irradiance\" \"handle\" [\"" + (dir / "pixie.irr").string() + "\"] \"filemode\" ";
  RenderStats first, second;
  EXPECT_EQ(box(kCached + handle + "[\"rw\"]\n", {}, &first).rgba, a.rgba);  // missing: its first render, silently
  EXPECT_EQ(first.seededIrradianceRecords, 0u);
  EXPECT_EQ(box(kCached + handle + "[\"r\"]\n", {}, &second).rgba, a.rgba);
  EXPECT_EQ(second.seededIrradianceRecords, first.irradianceRecords);
  EXPECT_EQ(second.irradianceRecords, 0u);

  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  std::vector<std::string> messages;
  const std::string rib = test::cornellBox(RIBFARM_SOURCE_DIR, kSize, 1, "Option \"indirect\" \"seedfile\" [\"" + file + "\"]\n", kCached);
  EXPECT_EQ(renderOne(rib, {}, &messages).rgba, a.rgba);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("irradiance cache file \"" + file + "\": truncated or damaged"), std::string::npos) << messages[0];
  messages.clear();
  const std::string missing = test::cornellBox(RIBFARM_SOURCE_DIR, 4, 1, "Option \"indirect\" \"seedfile\" [\"" + (dir / "none.irr").string() + "\"]\n", kCached);
  EXPECT_EQ(renderOne(missing, {}, &messages).width, 4);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("none.irr\": cannot be opened"), std::string::npos) << messages[0];
  std::filesystem::remove_all(dir);
}

// A floor in front of a wall of radiance 1 and height 1 at x = 1.2, infinitely wide: the
// floor's indirectdiffuse() at x is (1 - a / sqrt(a^2 + 1)) / 2 with a = 1.2 - x. From sparse
// records (maxerror 0.4), the gradients carry each record along the slope towards the wall
// and the picture comes nearer the formula than Ward's weights alone bring it (a gradient of
// the wrong sign would carry it away). Not by much: the formula is convex, so a record's
// tangent falls below it, and Ward and Heckbert's estimate of the slope runs high near the
// wall with 16 x 16 cells.
TEST(GlobalIllumination, GradientsBringAFloorBesideAWallNearerTheFormula) {
  const auto dir = std::filesystem::temp_directory_path() / ("gi-wall-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "gatherer.sl") << "surface gatherer() { Ci = indirectdiffuse(P, faceforward(normalize(N), I), 256); Oi = 1; }\n";
  // Looking along +z at the floor z = 5; the wall x = 1.2 stands from it towards the camera.
  auto render = [&](bool gradients) {
    const std::string rib = "Format 32 32 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\nOption \"searchpath\" \"shader\" [\"" +
                            dir.string() + "\"]\nProjection \"orthographic\"\nScreenWindow -1 1 -1 1\nWorldBegin\n"
                            "AttributeBegin\nAttribute \"indirect\" \"maxerror\" [0.4] \"gradients\" [" + (gradients ? "1" : "0") +
                            "]\nSurface \"gatherer\"\nPolygon \"P\" [-1.2 -1.2 5  1.2 -1.2 5  1.2 1.2 5  -1.2 1.2 5]\nAttributeEnd\n"
                            "Surface \"constant\"\nPolygon \"P\" [1.2 -50 5  1.2 50 5  1.2 50 4  1.2 -50 4]\nWorldEnd\n";
    std::vector<std::string> messages;
    RenderStats stats;
    auto frames = testing::scenes(rib, &messages);
    EXPECT_EQ(frames.size(), 1u);
    auto image = frames.empty() ? std::nullopt
                                : renderFrame(*frames.front(), {}, [&](const rib::Diagnostic& d) { messages.push_back(d.format()); }, &stats);
    for (const std::string& m : messages) ADD_FAILURE() << m;
    EXPECT_GT(stats.irradianceRecords, 0u);
    return image ? *image : image::RenderedImage{};
  };
  const image::RenderedImage with = render(true), without = render(false);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(with.width, 32);
  ASSERT_EQ(without.width, 32);
  auto rmse = [](const image::RenderedImage& im) {
    double sum = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const double a = 1.2 - (-1 + (x + 0.5) * 2 / 32.0), formula = (1 - a / std::sqrt(a * a + 1)) / 2;
        sum += (pixel(im, x, y, 1) - formula) * (pixel(im, x, y, 1) - formula);
      }
    return std::sqrt(sum / (32 * 32));
  };
  // 0.018 against 0.023 here; with the translation gradient's sign turned, 0.057.
  EXPECT_LT(rmse(with), 0.9 * rmse(without)) << rmse(with) << " " << rmse(without);
  EXPECT_LT(rmse(with), 0.03) << rmse(with);
}

// Gathers with no samples, a huge maxerror, zero and NaN normals, and a cache asked of each.
TEST(GlobalIllumination, ExtremeGathersGiveFinitePixels) {
  const auto dir = std::filesystem::temp_directory_path() / ("gi-extreme-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "extreme.sl") << "surface extreme() {\n"
                                       "  color a = indirectdiffuse(P, N, 0, \"maxerror\", 1e30);\n"
                                       "  color b = indirectdiffuse(P, normal(0, 0, 0));\n"
                                       "  float c = occlusion(P, normal(0, 0, 0) / 0, 4, \"maxerror\", 0.5);\n"
                                       "  float d = occlusion(P, N, 1e9, \"maxdist\", -1, \"maxerror\", -3);\n"
                                       "  Ci = a + b + c + d; Oi = 1;\n}\n";
  const std::string rib = "Format 24 24 1\nPixelSamples 1 1\nOption \"searchpath\" \"shader\" [\"" + dir.string() +
                          "\"]\nProjection \"perspective\" \"fov\" [60]\nTranslate 0 0 3\nWorldBegin\n"
                          "Attribute \"indirect\" \"maxerror\" [1e30] \"nsamples\" [0]\nSurface \"extreme\"\n"
                          "Sphere 0.5 -0.5 0.5 360\nPolygon \"P\" [-2 -0.5 -2  -2 -0.5 2  2 -0.5 2  2 -0.5 -2]\nWorldEnd\n";
  std::vector<std::string> messages;
  RenderStats stats;
  auto frames = testing::scenes(rib, &messages);
  ASSERT_EQ(frames.size(), 1u);
  const auto rendered = renderFrame(*frames.front(), {}, [&](const rib::Diagnostic& d) { messages.push_back(d.format()); }, &stats);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(rendered);
  for (const std::string& m : messages) ADD_FAILURE() << m;
  EXPECT_GT(stats.irradianceRecords, 0u);
  for (float v : rendered->rgba) ASSERT_TRUE(std::isfinite(v));
  float sum = 0;
  for (float v : rendered->rgba) sum += v;
  EXPECT_GT(sum, 0);
}

// Pixie's ambientocclusion light, which reads the lit surface's P and N: a floor is darker
// under a sphere than far from it, and darker still with the cache's lookups as without.
TEST(GlobalIllumination, PixiesAmbientOcclusionLightSeesTheSurface) {
  const std::string source = "peers/pixie-2.2.6/shaders/ambientocclusion.sl";
  RIBFARM_SKIP_WITHOUT_SHARED(source);
  const auto dir = std::filesystem::temp_directory_path() / ("gi-pixie-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(test::sharedFile(source), dir / "ambientocclusion.sl");
  auto floor = [&](const std::string& attributes) {
    return renderOne("Format 32 16 1\nPixelSamples 1 1\nOption \"searchpath\" \"shader\" [\"" + dir.string() +
                     "\"]\nProjection \"orthographic\"\nScreenWindow -2 2 -1 1\nRotate -90 1 0 0\nTranslate 0 -3 0\n"
                     "WorldBegin\n" + attributes + "LightSource \"ambientocclusion\" 1 \"numSamples\" [64]\n"
                     "Surface \"matte\"\nPolygon \"P\" [-2 0 -1  -2 0 1  2 0 1  2 0 -1]\n"
                     "AttributeBegin\nTranslate -1 0.6 0\nSphere 0.5 -0.5 0.5 360\nAttributeEnd\nWorldEnd\n");
  };
  const image::RenderedImage traced = floor(""), cached = floor("Attribute \"indirect\" \"maxerror\" [0.2]\n");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(traced.width, 32);
  // Beside the sphere's edge (x = -1.56) against the far end (x = 1.56), on the floor's middle row.
  EXPECT_LT(pixel(traced, 3, 8, 0), 0.9f * pixel(traced, 28, 8, 0));
  EXPECT_GT(pixel(traced, 28, 8, 0), 0.95f);
  EXPECT_LT(pixel(cached, 3, 8, 0), 0.9f * pixel(cached, 28, 8, 0));
}

}  // namespace
}  // namespace ribfarm::render
