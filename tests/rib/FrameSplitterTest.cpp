#include <gtest/gtest.h>

#include "renderer/rib/FrameSplitter.h"
#include "tests/rib/RecordingHandler.h"

namespace ribfarm::rib {
namespace {

std::vector<FrameChunk> split(std::string_view text) {
  std::vector<FrameChunk> frames;
  FrameSplitter splitter([&](FrameChunk&& f) { frames.push_back(std::move(f)); });
  RibReader reader(splitter, nullptr);
  reader.feed(text.data(), text.size());
  reader.finish();
  splitter.finish();
  return frames;
}

std::vector<std::string> requestNames(const std::string& rib) {
  std::vector<std::string> n;
  for (const auto& r : testing::parse(rib).requests) n.emplace_back(r.name());
  return n;
}

// With source markers, a frame read alone gives every request (and diagnostic) the input's
// own file name and line, however the header and the frame were put together.
TEST(FrameSplitter, SourceMarkersKeepTheInputsLines) {
  const std::string text =
      "Format 32 24 1\n"                                  // 1
      "\n# a comment line\n"                              // 2-3
      "Display \"f.tif\" \"file\" \"rgba\"\n"             // 4
      "FrameBegin 1\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n"  // 5-9
      "FrameBegin 2\n\n\nWorldBegin\n"                    // 10-13
      "Sphere 1 -1 1 360 \"bogus\" [1]\n"                  // 14
      "WorldEnd\nFrameEnd\n";                              // 15-16
  std::vector<FrameChunk> frames;
  FrameSplitter splitter([&](FrameChunk&& f) { frames.push_back(std::move(f)); }, {}, true);
  RibReader reader(splitter, [](const Diagnostic&) {}, {{}, "shot \"7\".rib"});
  reader.feed(text.data(), text.size());
  reader.finish();
  splitter.finish();
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_NE(frames[1].rib.find("##ribfarm-source 1 \"shot \\\"7\\\".rib\"\n"), std::string::npos) << frames[1].rib;
  auto f2 = testing::parse(frames[1].rib, 0, "frame 2");
  ASSERT_FALSE(f2.requests.empty());
  std::vector<std::pair<std::string, int64_t>> where, expected{{"Format", 1},     {"Display", 4},  {"FrameBegin", 10},
                                                               {"WorldBegin", 13}, {"Sphere", 14}, {"WorldEnd", 15},
                                                               {"FrameEnd", 16}};
  for (const Request& r : f2.requests) {
    EXPECT_EQ(r.where.file, "shot \"7\".rib");
    where.emplace_back(std::string(r.name()), r.where.line);
  }
  EXPECT_EQ(where, expected);
  // The markers are the reader's: its handler sees the input's own comment only.
  EXPECT_EQ(f2.comments, (std::vector<std::pair<std::string, bool>>{{" a comment line", false}}));
  ASSERT_FALSE(f2.diagnostics.empty());
  EXPECT_EQ(f2.messages()[0].rfind("shot \"7\".rib:14: Sphere", 0), 0u) << f2.messages()[0];
}

TEST(FrameSplitter, EachFrameCarriesTheHeaderBeforeIt) {
  auto frames = split(testing::readFileBytes(RIBFARM_SOURCE_DIR "/scenes/corpus/multi_frame.rib"));
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].number, 1);
  EXPECT_EQ(frames[2].number, 3);
  // Frame 1 sees Format 64 48; frames 2 and 3 also see the Format 128 96 given between frames.
  auto f1 = testing::parse(frames[0].rib);
  auto f2 = testing::parse(frames[1].rib);
  ASSERT_TRUE(f1.ok && f2.ok);
  int formats1 = 0, formats2 = 0;
  for (const auto& r : f1.requests) formats1 += r.id == RequestId::Format;
  for (const auto& r : f2.requests) formats2 += r.id == RequestId::Format;
  EXPECT_EQ(formats1, 1);
  EXPECT_EQ(formats2, 2);
  EXPECT_EQ(f1.requests.front().id, RequestId::Option);
  EXPECT_EQ(f1.requests.back().id, RequestId::FrameEnd);
  // Frames contain only their own FrameBegin.
  int begins = 0;
  for (const auto& r : f2.requests) begins += r.id == RequestId::FrameBegin;
  EXPECT_EQ(begins, 1);
  // The structure comments at the top come with every frame.
  EXPECT_EQ(frames[2].rib.rfind("##RenderMan RIB-Structure 1.1\n", 0), 0u);
}

TEST(FrameSplitter, ReferencesPerFrame) {
  auto frames = split(testing::readFileBytes(RIBFARM_SOURCE_DIR "/scenes/corpus/multi_frame.rib"));
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].references.archives, std::set<std::string>{"rocks.rib"});  // "ground" is inline
  EXPECT_EQ(frames[0].references.shaders, (std::set<std::string>{"sunlight", "terrain"}));
  EXPECT_EQ(frames[0].references.textures, std::set<std::string>{"rock.tex"});
  EXPECT_EQ(frames[1].references.archives, std::set<std::string>{"trees.rib.gz"});
  EXPECT_EQ(frames[1].references.textures, std::set<std::string>{"noise.tx"});
  EXPECT_EQ(frames[2].references.shaders, std::set<std::string>{"matte"});
  EXPECT_TRUE(frames[2].references.textures.empty());
}

// A Blobby's repelling ground planes read their depth maps: the frame reads them as textures.
TEST(FrameSplitter, ABlobbysDepthMapsAreTexturesItReads) {
  auto frames = split("FrameBegin 1\nWorldBegin\nBlobby 2 [1001 0 1003 0 16 0 2 0 1] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 "
                      "0.4 0.01 0.1 0] [\"ground.z\" \"\"]\nWorldEnd\nFrameEnd\n");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].references.textures, (std::set<std::string>{"ground.z"}));
}

// Each world block outside a frame is a frame numbered 1, 2, ... (as GraphicsState numbers
// them), written as that frame so that read alone it keeps its number.
// A file made in a frame stays for the frames after it, as on one renderer's disk: each makes
// it again, and the frame itself only before its image is done.
TEST(FrameSplitter, AMakeRequestInAFrameIsMadeAgainByTheFramesAfterIt) {
  auto frames = split(
      "FrameBegin 1\nMakeTexture \"given.tif\" \"given.tx\" \"periodic\" \"periodic\" \"box\" 1 1\n"
      "Display \"key.z\" \"zfile\" \"z\"\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\n"
      "MakeShadow \"key.z\" \"key.shad\"\nFrameEnd\n"
      "FrameBegin 2\nWorldBegin\nSurface \"paintedplastic\" \"texturename\" \"given.tx\"\nSphere 1 -1 1 360\n"
      "WorldEnd\nFrameEnd\n");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(requestNames(frames[0].rib),
            (std::vector<std::string>{"FrameBegin", "MakeTexture", "Display", "WorldBegin", "Sphere", "WorldEnd", "FrameEnd"}));
  EXPECT_EQ(frames[0].references.textures, (std::set<std::string>{"given.tif"}));
  EXPECT_EQ(frames[0].references.texturesMade, (std::set<std::string>{"given.tx"}));
  EXPECT_EQ(requestNames(frames[1].rib),
            (std::vector<std::string>{"MakeTexture", "MakeShadow", "FrameBegin", "WorldBegin", "Surface", "Sphere",
                                      "WorldEnd", "FrameEnd"}));
  // Frame 2 makes what it reads; it reads what the makes read.
  EXPECT_EQ(frames[1].references.textures, (std::set<std::string>{"given.tif", "key.z"}));
  EXPECT_EQ(frames[1].references.texturesMade, (std::set<std::string>{"given.tx", "key.shad"}));
}

TEST(FrameSplitter, WorldBlocksWithoutFrameBeginAreNumberedFrames) {
  auto frames = split("Format 10 10 1\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nWorldBegin\nDisk 0 1 360\nWorldEnd\n");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(frames[0].implicit);
  EXPECT_EQ(frames[0].number, 1);
  EXPECT_EQ(frames[1].number, 2);
  EXPECT_EQ(requestNames(frames[1].rib),
            (std::vector<std::string>{"Format", "FrameBegin", "WorldBegin", "Disk", "WorldEnd", "FrameEnd"}));
  EXPECT_NE(frames[1].rib.find("FrameBegin 2"), std::string::npos) << frames[1].rib;
}

TEST(FrameSplitter, AnUnfinishedFrameIsStillEmitted) {
  auto frames = split("FrameBegin 5\nWorldBegin\nSphere 1 -1 1 360\n");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].number, 5);
  EXPECT_EQ(requestNames(frames[0].rib), (std::vector<std::string>{"FrameBegin", "WorldBegin", "Sphere"}));
}

TEST(FrameSplitter, BinaryFramesReadBack) {
  std::vector<FrameChunk> frames;
  FrameSplitter splitter([&](FrameChunk&& f) { frames.push_back(std::move(f)); }, {RibEncoding::Binary, true, true});
  RibReader reader(splitter, nullptr);
  std::string text = testing::readFileBytes(RIBFARM_SOURCE_DIR "/scenes/corpus/multi_frame.rib");
  reader.feed(text.data(), text.size());
  reader.finish();
  splitter.finish();
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(uint8_t(frames[0].rib[0]), 0x1f);  // gzip
  auto f = testing::parse(frames[0].rib);
  EXPECT_TRUE(f.ok);
  EXPECT_EQ(f.requests.back().id, RequestId::FrameEnd);
}

}  // namespace
}  // namespace ribfarm::rib
