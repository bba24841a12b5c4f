// Texture filtering over the pixel's footprint on the surface: a checkered floor receding to
// the horizon, one sample a pixel, against the same floor sampled 144 times a pixel without
// filtering (the box-filtered picture the footprint stands for).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "renderer/image/ImageDifference.h"
#include "renderer/rib/RibReader.h"
#include "renderer/shading/Texture.h"
#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

// The floor y = 0 from z = 1 to 60 under a camera 1 above it looking along +z; the texture
// repeats 64 checks across it each way, each check 4 texels.
image::RenderedImage floorRender(const std::string& map, int samples, float width) {
  const std::string dir = testing::scratchDir().string();
  std::ofstream(dir + "/texshow.sl") << "surface texshow(string map = \"\"; float width = 1) {\n  Oi = 1;\n"
                                        "  Ci = color texture(map, \"width\", width);\n}\n";
  const std::string n = std::to_string(samples);
  // Every sample shaded: the reference's 144 samples a pixel integrate the texture.
  return testing::renderOne(testing::kEverySampleShaded + "Option \"searchpath\" \"shader\" [\"" + dir + ":&\"]\nFormat 64 32 1\nPixelSamples " + n + " " + n +
                            "\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" 40\nTranslate 0 -1 0\nWorldBegin\n"
                            "Surface \"texshow\" \"string map\" \"" + map + "\" \"float width\" " + std::to_string(width) +
                            "\nPatch \"bilinear\" \"P\" [-10 0 1  10 0 1  -10 0 60  10 0 60]\nWorldEnd\n");
}

TEST(TextureFiltering, AGrazingFloorIsFilteredOverItsFootprint) {
  const std::string picture = testing::writeImage("checks.tif", 256, 256, [](int x, int y) {
    const float v = ((x / 4 + y / 4) % 2) ? 1.f : 0.f;
    return Vec3f{v, v, v};
  });
  const std::string map = (testing::scratchDir() / "checks.tx").string();
  const std::string rib = "MakeTexture \"" + picture + "\" \"" + map + "\" \"periodic\" \"periodic\" \"box\" 1 1\n";
  TextureMaker maker({});
  rib::RibReader reader(maker, {});
  reader.feed(rib.data(), rib.size());
  reader.finish();
  const auto reference = floorRender(map, 12, 0);
  const auto filtered = floorRender(map, 1, 1);
  const auto unfiltered = floorRender(map, 1, 0);
  testing::keepRender(reference, "texture-floor-reference");
  testing::keepRender(filtered, "texture-floor-filtered");
  const double filteredDb = image::peakSignalToNoise(reference, filtered);
  const double unfilteredDb = image::peakSignalToNoise(reference, unfiltered);
  std::printf("grazing floor against 144 unfiltered samples a pixel: filtered %.1f dB, unfiltered %.1f dB\n", filteredDb,
              unfilteredDb);
  EXPECT_GT(filteredDb, unfilteredDb + 3);
}

}  // namespace
}  // namespace ribfarm::shading
