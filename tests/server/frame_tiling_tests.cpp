// A frame cut into tasks without sockets or clocks: the auto grid follows frames and workers,
// a job's COLUMNSxROWS is read strictly, tiles too small for a pixel are left out, and a
// crop's pixel window is the renderer's.
#include <gtest/gtest.h>

#include "server/FrameTiling.h"

using namespace ribfarm::server;

namespace {

ribfarm::state::Options options(int width, int height) {
  ribfarm::state::Options o;
  o.xResolution = width;
  o.yResolution = height;
  return o;
}

}  // namespace

TEST(FrameTiling, AutoGridKeepsWholeFramesWhileThereAreEnoughFrames) {
  EXPECT_EQ(autoGrid(8, 4, 640, 480), (Grid{1, 1}));
  EXPECT_EQ(autoGrid(4, 4, 640, 480), (Grid{1, 1}));
  EXPECT_EQ(autoGrid(0, 4, 640, 480), (Grid{1, 1})) << "no frames: nothing to cut";
}

TEST(FrameTiling, AutoGridGivesEveryWorkerFourTilesNoneUnder32Pixels) {
  EXPECT_EQ(autoGrid(1, 4, 640, 480), (Grid{4, 4})) << "16 tiles for 4 workers";
  EXPECT_EQ(autoGrid(2, 4, 640, 480), (Grid{3, 3})) << "8 tiles a frame at least";
  EXPECT_EQ(autoGrid(1, 4, 64, 40), (Grid{2, 1})) << "tiles of 32 pixels at least";
  EXPECT_EQ(autoGrid(1, 4, 16, 16), (Grid{1, 1}));
}

TEST(FrameTiling, AGridIsColumnsByRowsUpTo64) {
  EXPECT_EQ(parseGrid("2x3"), (Grid{2, 3}));
  EXPECT_EQ(parseGrid("4X1"), (Grid{4, 1}));
  EXPECT_EQ(parseGrid("64x64"), (Grid{64, 64}));
  for (const char* bad : {"", "auto", "2", "2x", "x2", "0x2", "2x0", "65x1", "2x2x", "2x2 ", "2*2", "-1x2"})
    EXPECT_EQ(parseGrid(bad), std::nullopt) << bad;
}

TEST(FrameTiling, AFramesGridIsItsJobsElseAuto) {
  EXPECT_EQ(frameGrid(Grid{5, 2}, 1, 4, options(640, 480)), (Grid{5, 2}));
  EXPECT_EQ(frameGrid(std::nullopt, 1, 4, options(640, 480)), (Grid{4, 4}));
  EXPECT_EQ(frameGrid(std::nullopt, 1, 4, options(64, 40)), (Grid{2, 1})) << "auto follows the frame's size";
}

TEST(FrameTiling, TaskCropsCoverTheCropWindowAndSkipEmptyTiles) {
  ribfarm::state::Options o = options(4, 2);
  const auto crops = taskCrops(o, {2, 1});
  ASSERT_EQ(crops.size(), 2u);
  EXPECT_EQ(pixelWindow(crops[0], o), (PixelWindow{0, 0, 2, 2}));
  EXPECT_EQ(pixelWindow(crops[1], o), (PixelWindow{2, 0, 2, 2}));
  // 8 columns of a 4-pixel frame: half the tiles hold no pixel.
  const auto thin = taskCrops(o, {8, 1});
  EXPECT_EQ(thin.size(), 4u);
  uint64_t pixels = 0;
  for (const auto& crop : thin) pixels += pixelWindow(crop, o).pixels();
  EXPECT_EQ(pixels, 8u) << "the tiles kept still cover every pixel";
}

TEST(FrameTiling, AFrameWithoutPixelsKeepsItsWholeWindow) {
  ribfarm::state::Options o = options(64, 64);
  o.cropWindow = {0.5f, 0.5f, 0, 1};  // no column
  const auto crops = taskCrops(o, {2, 2});
  ASSERT_EQ(crops.size(), 1u);
  EXPECT_EQ(crops[0], o.cropWindow);
}

TEST(FrameTiling, APixelWindowFollowsTheCrop) {
  const ribfarm::state::Options o = options(100, 50);
  EXPECT_EQ(pixelWindow({0, 1, 0, 1}, o), (PixelWindow{0, 0, 100, 50}));
  EXPECT_EQ(pixelWindow({0.5f, 1, 0, 0.5f}, o), (PixelWindow{50, 0, 50, 25}));
  EXPECT_EQ(pixelWindow({0.5f, 1, 0, 0.5f}, o).pixels(), 1250u);
  EXPECT_EQ((PixelWindow{0, 0, -3, 4}).pixels(), 0u) << "an inverted window holds nothing";
}
