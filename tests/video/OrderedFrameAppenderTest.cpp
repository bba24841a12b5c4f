// OrderedFrameAppender: frames reported in any order make the same video, each appended as
// soon as its predecessors are; a missing or failed frame fails the video by its number.
#include <algorithm>
#include <random>
#include <thread>

#include "tests/video/VideoTestSupport.h"
#include "video/OrderedFrameAppender.h"
#include "video/VideoError.h"

namespace ribfarm::video::test {
namespace {

// Frame files numbered first.. on disk, with their pixels.
struct FrameFiles {
  std::vector<int> numbers;
  std::vector<std::string> paths;
  std::vector<FrameImage> images;
};

FrameFiles writeFrames(const ScratchDir& dir, std::vector<int> numbers, int width = 48, int height = 32) {
  FrameFiles f;
  f.numbers = std::move(numbers);
  for (int n : f.numbers) {
    f.images.push_back(syntheticFrame(width, height, n));
    f.paths.push_back(dir.file("frame" + std::to_string(n) + ".png"));
    writeImage(f.paths.back(), f.images.back());
  }
  return f;
}

VideoOptions lossless() {
  VideoOptions o;
  o.codec = Codec::Ffv1;
  return o;
}

std::string finishError(OrderedFrameAppender& video) {
  try {
    video.finish();
  } catch (const VideoError& e) {
    return e.what();
  }
  ADD_FAILURE() << "finish() did not fail";
  return {};
}

TEST(OrderedFrameAppenderTest, OutOfOrderReportsGiveTheSameVideo) {
  ScratchDir dir;
  FrameFiles f = writeFrames(dir, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 20});  // gaps: --frames 1-10,12,20
  std::string path = dir.file("shuffled.mkv");
  OrderedFrameAppender video(path, f.numbers, lossless());
  std::vector<size_t> order(f.numbers.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  for (size_t i : order) video.frameDone(f.numbers[i], f.paths[i]);
  video.finish();
  auto decoded = decodeVideo(path);
  ASSERT_EQ(decoded.size(), f.images.size());
  for (size_t i = 0; i < decoded.size(); ++i) EXPECT_EQ(decoded[i].rgb, f.images[i].rgb) << "frame " << f.numbers[i];
}

TEST(OrderedFrameAppenderTest, EachFrameIsAppendedOnceItsPredecessorsAreDone) {
  ScratchDir dir;
  FrameFiles f = writeFrames(dir, {1, 2, 3, 4, 5});
  OrderedFrameAppender video(dir.file("eager.mkv"), f.numbers, lossless());
  video.frameDone(3, f.paths[2]);
  video.frameDone(2, f.paths[1]);
  EXPECT_EQ(video.appended(), 0);  // frame 1 is still rendering
  video.frameDone(1, f.paths[0]);
  EXPECT_EQ(video.appended(), 3);
  video.frameDone(5, f.paths[4]);
  EXPECT_EQ(video.appended(), 3);
  video.frameDone(4, f.paths[3]);
  EXPECT_EQ(video.appended(), 5);  // complete with the last report, before finish()
  video.finish();
  EXPECT_EQ(probe(dir.file("eager.mkv")).frames, 5);
}

TEST(OrderedFrameAppenderTest, ReportsFromManyThreads) {
  ScratchDir dir;
  std::vector<int> numbers(16);
  std::iota(numbers.begin(), numbers.end(), 1);
  FrameFiles f = writeFrames(dir, numbers, 32, 16);
  std::string path = dir.file("threads.mkv");
  OrderedFrameAppender video(path, f.numbers, lossless());
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w) {
    workers.emplace_back([&, w] {
      for (size_t i = size_t(w); i < f.numbers.size(); i += 4) video.frameDone(f.numbers[i], f.paths[i]);
    });
  }
  for (auto& t : workers) t.join();
  video.finish();
  auto decoded = decodeVideo(path);
  ASSERT_EQ(decoded.size(), f.images.size());
  for (size_t i = 0; i < decoded.size(); ++i) EXPECT_EQ(decoded[i].rgb, f.images[i].rgb) << "frame " << f.numbers[i];
}

TEST(OrderedFrameAppenderTest, AMissingFrameFailsTheVideoByNumber) {
  ScratchDir dir;
  FrameFiles f = writeFrames(dir, {1, 2, 3, 4, 5});
  std::string path = dir.file("gap.mp4");
  OrderedFrameAppender video(path, f.numbers);
  for (int i : {0, 1, 3, 4}) video.frameDone(f.numbers[size_t(i)], f.paths[size_t(i)]);
  EXPECT_EQ(video.appended(), 2);
  EXPECT_EQ(finishError(video), path + ": frame 3 is missing; the video stops before it");
  EXPECT_FALSE(std::filesystem::exists(path)) << "no video with a silent gap";
}

TEST(OrderedFrameAppenderTest, AFailedFrameFailsTheVideoByNumber) {
  ScratchDir dir;
  FrameFiles f = writeFrames(dir, {1, 2, 3});
  std::string path = dir.file("failed.mp4");
  OrderedFrameAppender video(path, f.numbers);
  video.frameDone(1, f.paths[0]);
  video.frameFailed(2, "worker node7 lost");
  video.frameDone(3, f.paths[2]);  // ignored: the video has failed
  EXPECT_EQ(video.failure().value_or(""), path + ": frame 2 failed: worker node7 lost");
  EXPECT_EQ(finishError(video), path + ": frame 2 failed: worker node7 lost");
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(OrderedFrameAppenderTest, AnUnreadableFrameFailsTheVideoByNumber) {
  ScratchDir dir;
  FrameFiles f = writeFrames(dir, {1, 2});
  std::string path = dir.file("unreadable.mp4");
  OrderedFrameAppender video(path, f.numbers);
  video.frameDone(1, f.paths[0]);
  std::string missing = dir.file("not-there.png");
  try {
    video.frameDone(2, missing);
    ADD_FAILURE() << "frameDone did not fail";
  } catch (const VideoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": frame 2: " + missing + ": reading the frame:", 0), 0u) << e.what();
  }
  EXPECT_NE(finishError(video).find("frame 2"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(OrderedFrameAppenderTest, UnknownAndRepeatedFramesAreRefused) {
  ScratchDir dir;
  FrameFiles f = writeFrames(dir, {1, 2});
  std::string path = dir.file("refuse.mkv");
  OrderedFrameAppender video(path, f.numbers, lossless());
  EXPECT_THROW(video.frameDone(9, f.paths[0]), VideoError);
  video.frameDone(1, f.paths[0]);
  try {
    video.frameDone(1, f.paths[0]);
    ADD_FAILURE() << "a second report of frame 1 was taken";
  } catch (const VideoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": frame 1 was reported done twice");
  }
  EXPECT_THROW(OrderedFrameAppender(dir.file("x.mkv"), {1, 2, 1}), VideoError);
  EXPECT_THROW(OrderedFrameAppender(dir.file("x.mkv"), {}), VideoError);
}

}  // namespace
}  // namespace ribfarm::video::test
