// A static archive read by every frame is built once per process, and placing it from the
// cache gives the same pixels as reading its primitives inline.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "renderer/render/StaticGeometryCache.h"
#include "tests/support/render/InMemoryRender.h"
#include "tests/support/render/ParsedRequest.h"

namespace ribfarm::render {
namespace {

const char* kCity =
    "AttributeBegin\nColor [0.8 0.7 0.6]\n"
    "PointsPolygons [4 4] [0 1 2 3 4 5 6 7] \"P\" [-2 -1 0 0 -1 0 0 1 0 -2 1 0  0.5 -1 1 2 -1 1 2 1 1 0.5 1 1]\n"
    "Sphere 0.5 -0.5 0.5 360\nAttributeEnd\n";

std::string frames(const std::string& archiveRequest) {
  std::string rib = "Format 64 32 1\nProjection \"perspective\" \"fov\" [40]\n";
  for (int f = 1; f <= 3; ++f) {
    rib += "FrameBegin " + std::to_string(f) + "\nTranslate 0 0 6\nWorldBegin\n";
    rib += "LightSource \"distantlight\" 1 \"from\" [" + std::to_string(f) + " 2 -3] \"to\" [0 0 0]\n";
    rib += "Surface \"matte\"\n" + archiveRequest + "WorldEnd\nFrameEnd\n";
  }
  return rib;
}

// Surfaces cut for their size on the image are built anew for another camera; the others not.
TEST(GeometryCache, SurfacesCutForTheImageAreKeyedByTheCamera) {
  const state::Matrix4 toRaster = state::scaleMatrix(100, 100, 1);
  const geometry::Tessellation nearer(state::translateMatrix(0, 0, 5), toRaster, 0.1f);
  const geometry::Tessellation farther(state::translateMatrix(0, 0, 50), toRaster, 0.1f);
  struct Case {
    const char* rib;
    bool followsCamera;
  };
  for (const Case& c : {Case{"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [] [] [] [] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n", true},
                        Case{"Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]\n", true},
                        Case{"Patch \"bilinear\" \"P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n", true},
                        Case{"Polygon \"P\" [0 0 0 1 0 0 1 1 0]\n", false}}) {
    state::Primitive p;
    p.request = testing::parseRequest(c.rib);
    p.attributes = std::make_shared<state::Attributes>();
    const state::Primitive* group[] = {&p};
    EXPECT_EQ(geometryKey(group, nearer) != geometryKey(group, farther), c.followsCamera) << c.rib;
  }
}

// A Blobby's repelling plane reads its ground from a depth map: the map's contents are in the
// key, so a frame rendered again after the map changed under the same name builds anew.
TEST(GeometryCache, ABlobbysDepthMapContentsAreInItsKey) {
  const auto map = std::filesystem::temp_directory_path() / ("ribfarm-ground-" + std::to_string(getpid()) + ".z");
  state::Primitive p;
  p.request = testing::parseRequest("Blobby 2 [1001 0 1003 0 16 0 2 0 1] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 0.4 0.01 0.1 0] [\"" +
                                    map.string() + "\"]\n");
  p.attributes = std::make_shared<state::Attributes>();
  const state::Primitive* group[] = {&p};
  const geometry::Tessellation tessellation;
  const GeometryKey missing = geometryKey(group, tessellation);
  std::ofstream(map, std::ios::binary) << "depths of one ground";
  const GeometryKey first = geometryKey(group, tessellation);
  std::ofstream(map, std::ios::binary) << "depths of another one";
  const GeometryKey changed = geometryKey(group, tessellation);
  std::ofstream(map, std::ios::binary) << "depths of one ground";
  EXPECT_NE(first, missing);
  EXPECT_NE(changed, first);
  EXPECT_EQ(geometryKey(group, tessellation), first);  // the same contents: the same entry
  std::filesystem::remove(map);
}

TEST(GeometryCache, StaticArchiveIsBuiltOncePerProcessAndRendersAsInline) {
  auto dir = std::filesystem::temp_directory_path() / ("ribfarm-cache-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string archive = (dir / "city.rib").string();
  std::ofstream(archive) << kCity;

  auto& cache = StaticGeometryCache::process();
  auto before = cache.counts();
  std::vector<std::string> messages;
  auto viaArchive = testing::scenes(frames("ReadArchive \"" + archive + "\"\n"), &messages);
  auto inlined = testing::scenes(frames(kCity), &messages);
  ASSERT_EQ(viaArchive.size(), 3u);
  ASSERT_EQ(inlined.size(), 3u);
  std::vector<float> builtFirst;
  for (size_t f = 0; f < 3; ++f) {
    auto a = renderFrame(*viaArchive[f], {}, {});
    if (f == 0 && a) builtFirst = a->rgba;
    auto b = renderFrame(*inlined[f], {}, {});
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->rgba.size(), b->rgba.size());
    size_t differ = 0;
    float worst = 0;
    for (size_t i = 0; i < a->rgba.size(); ++i) {
      differ += a->rgba[i] != b->rgba[i];
      worst = std::max(worst, std::fabs(a->rgba[i] - b->rgba[i]));
    }
    // The archive is traced through an (identity) Embree instance: the same picture to
    // rounding, and a few ulps at most where it differs.
    EXPECT_LT(differ, a->rgba.size() / 100) << "frame " << f + 1;
    EXPECT_LT(worst, 1e-6f) << "frame " << f + 1;
    EXPECT_GT(a->rgba[(16 * 64 + 32) * 4 + 3], 0.f);  // the geometry is there
  }
  auto after = cache.counts();
  EXPECT_EQ(after.builds - before.builds, 1u);
  EXPECT_EQ(after.reuses - before.reuses, 2u);
  // Built or reused, the archive gives bit-identical pixels (what lets hosts share frames).
  auto again = renderFrame(*viaArchive[0], {}, {});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->rgba, builtFirst);
  after = cache.counts();

  // An edited archive is a different entry.
  std::ofstream(archive) << "Sphere 1 -1 1 360\n";
  auto edited = testing::scenes(frames("ReadArchive \"" + archive + "\"\n"), &messages);
  ASSERT_EQ(edited.size(), 3u);
  auto e = renderFrame(*edited[0], {}, {});
  ASSERT_TRUE(e);
  EXPECT_EQ(cache.counts().builds - after.builds, 1u);
  EXPECT_TRUE(messages.empty()) << messages.front();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ribfarm::render
