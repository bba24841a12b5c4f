// VideoEncoder: what ffprobe sees in each container, and every frame decoded back against
// its source (PSNR for H.264 and MJPEG, exact for FFV1); timestamps, odd sizes, errors.
#include <cmath>
#include <fstream>
#include <iterator>

#include "tests/video/VideoTestSupport.h"
#include "video/VideoEncoder.h"
#include "video/VideoError.h"

namespace ribfarm::video::test {
namespace {

constexpr int kFrames = 12;

std::vector<FrameImage> sequence(int width, int height, int count = kFrames) {
  std::vector<FrameImage> frames;
  for (int i = 0; i < count; ++i) frames.push_back(syntheticFrame(width, height, i));
  return frames;
}

void encode(const std::string& path, const std::vector<FrameImage>& frames, const VideoOptions& options = {}) {
  VideoEncoder video;
  video.open(path, frames[0].width, frames[0].height, options);
  for (const FrameImage& f : frames) video.append(f.pixels());
  video.finish();
  EXPECT_EQ(video.framesWritten(), int(frames.size()));
}

std::string expectError(const std::function<void()>& f) {
  try {
    f();
  } catch (const VideoError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no VideoError";
  return {};
}

TEST(VideoEncoderTest, Mp4H264ProbesAndDecodesAbove40dB) {
  ScratchDir dir;
  std::string path = dir.file("seq.mp4");
  auto frames = sequence(128, 96);
  encode(path, frames);
  Probe p = probe(path);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.pixelFormat, "yuv420p");
  EXPECT_EQ(p.width, 128);
  EXPECT_EQ(p.height, 96);
  EXPECT_EQ(p.frames, kFrames);
  EXPECT_EQ(p.frameRate, "24/1");
  EXPECT_NEAR(p.duration, kFrames / 24.0, 0.002);
  EXPECT_EQ(p.colorSpace, "bt709");
  EXPECT_EQ(p.colorPrimaries, "bt709");
  EXPECT_EQ(p.colorTransfer, "bt709");
  EXPECT_EQ(p.colorRange, "tv");

  auto decoded = decodeVideo(path);
  ASSERT_EQ(decoded.size(), frames.size());
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_GE(psnr(frames[i], decoded[i]), 40.0) << "frame " << i;
}

TEST(VideoEncoderTest, Mp4HasItsIndexFirst) {
  ScratchDir dir;
  std::string path = dir.file("fast.mp4");
  encode(path, sequence(32, 32, 3));
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t moov = bytes.find("moov"), mdat = bytes.find("mdat");
  ASSERT_NE(moov, std::string::npos);
  ASSERT_NE(mdat, std::string::npos);
  EXPECT_LT(moov, mdat) << "+faststart puts the moov atom before the media data";
}

TEST(VideoEncoderTest, FrameRateAndCrfReachTheFile) {
  ScratchDir dir;
  std::string path = dir.file("rate.mp4");
  VideoOptions options;
  options.fps = 30;
  options.crf = 30;
  options.preset = "ultrafast";
  auto frames = sequence(64, 48, 15);
  encode(path, frames, options);
  Probe p = probe(path);
  EXPECT_EQ(p.frameRate, "30/1");
  EXPECT_EQ(p.frames, 15);
  EXPECT_NEAR(p.duration, 0.5, 0.002);
}

TEST(VideoEncoderTest, AviMjpegIsFullRangeAndDecodes) {
  ScratchDir dir;
  std::string path = dir.file("seq.avi");
  auto frames = sequence(128, 96);
  encode(path, frames);
  Probe p = probe(path);
  EXPECT_EQ(p.codec, "mjpeg");
  EXPECT_EQ(p.pixelFormat, "yuvj420p");
  EXPECT_EQ(p.colorRange, "pc");
  EXPECT_EQ(p.frames, kFrames);
  EXPECT_EQ(p.frameRate, "24/1");
  EXPECT_NEAR(p.duration, kFrames / 24.0, 0.002);
  auto decoded = decodeVideo(path);
  ASSERT_EQ(decoded.size(), frames.size());
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_GE(psnr(frames[i], decoded[i]), 35.0) << "frame " << i;
}

TEST(VideoEncoderTest, LosslessFfv1IsExactInMkvAndAvi) {
  ScratchDir dir;
  auto frames = sequence(65, 47);  // odd: FFV1 keeps the exact size
  for (const char* name : {"seq.mkv", "lossless.avi"}) {
    std::string path = dir.file(name);
    VideoOptions options;
    options.codec = Codec::Ffv1;
    encode(path, frames, options);
    Probe p = probe(path);
    EXPECT_EQ(p.codec, "ffv1") << name;
    EXPECT_EQ(p.width, 65);
    EXPECT_EQ(p.height, 47);
    EXPECT_EQ(p.frames, kFrames);
    EXPECT_NEAR(p.duration, kFrames / 24.0, 0.002);
    auto decoded = decodeVideo(path);
    ASSERT_EQ(decoded.size(), frames.size());
    for (size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(decoded[i].rgb, frames[i].rgb) << name << " frame " << i;
  }
}

TEST(VideoEncoderTest, FloatRgbaEqualsItsQuantisedBytes) {
  ScratchDir dir;
  FrameImage bytes = syntheticFrame(40, 30, 5);
  std::vector<float> rgba(40 * 30 * 4);
  for (size_t p = 0; p < 40 * 30; ++p) {
    for (size_t c = 0; c < 3; ++c) rgba[p * 4 + c] = bytes.rgb[p * 3 + c] / 255.f;
    rgba[p * 4 + 3] = 1;
  }
  rgba[0] = 7.f;           // clamps to 255
  rgba[1] = -1.f;          // clamps to 0
  rgba[2] = std::nanf("");  // NaN is black, not garbage
  bytes.rgb[0] = 255;
  bytes.rgb[1] = 0;
  bytes.rgb[2] = 0;
  std::string path = dir.file("float.mkv");
  VideoEncoder video;
  video.open(path, 40, 30);
  video.append(RgbaFloatPixels{40, 30, rgba});
  video.finish();
  auto decoded = decodeVideo(path);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].rgb, bytes.rgb);
}

TEST(VideoEncoderTest, OddSizesArePaddedForSubsampledCodecs) {
  ScratchDir dir;
  auto frames = sequence(65, 47, 4);
  for (const char* name : {"odd.mp4", "odd.avi"}) {
    std::string path = dir.file(name);
    VideoEncoder video;
    video.open(path, 65, 47);
    EXPECT_EQ(video.codedWidth(), 66);
    EXPECT_EQ(video.codedHeight(), 48);
    for (const FrameImage& f : frames) video.append(f.pixels());
    video.finish();
    Probe p = probe(path);
    EXPECT_EQ(p.width, 66) << name;
    EXPECT_EQ(p.height, 48) << name;
    auto decoded = decodeVideo(path);
    ASSERT_EQ(decoded.size(), frames.size());
    for (size_t i = 0; i < frames.size(); ++i) EXPECT_GE(psnr(frames[i], decoded[i]), 35.0) << name << " frame " << i;
  }
}

TEST(VideoEncoderTest, ErrorsNameTheFileAndTheStep) {
  ScratchDir dir;
  EXPECT_EQ(expectError([&] { VideoEncoder().open(dir.file("a.mov"), 8, 8); }),
            dir.file("a.mov") + ": cannot tell the container from the extension \".mov\" (use .mp4, .avi or .mkv, or choose the container)");
  std::string unwritable = dir.file("no/such/dir/a.mp4");
  EXPECT_EQ(expectError([&] { VideoEncoder().open(unwritable, 8, 8); }),
            unwritable + ": opening the file for writing: No such file or directory");
  VideoOptions badPreset;
  badPreset.preset = "fastest";
  EXPECT_NE(expectError([&] { VideoEncoder().open(dir.file("p.mp4"), 8, 8, badPreset); }).find("\"fastest\" is not an x264 preset"),
            std::string::npos);
  VideoOptions ffv1InMp4;
  ffv1InMp4.codec = Codec::Ffv1;
  EXPECT_NE(expectError([&] { VideoEncoder().open(dir.file("l.mp4"), 8, 8, ffv1InMp4); }).find("FFV1 cannot go in MP4"), std::string::npos);
  EXPECT_NE(expectError([&] { VideoEncoder().open(dir.file("z.mp4"), 0, 8); }).find("frame size 0x8 is outside"), std::string::npos);

  std::string path = dir.file("size.mp4");
  VideoEncoder video;
  video.open(path, 32, 32);
  FrameImage small = syntheticFrame(16, 16, 0);
  EXPECT_EQ(expectError([&] { video.append(small.pixels()); }), path + ": frame 0 is 16x16, the video is 32x32");
  std::vector<uint8_t> truncated(10);
  EXPECT_NE(expectError([&] { video.append(Rgb8Pixels{32, 32, truncated}); }).find("frame 0 has 10 values"), std::string::npos);
  EXPECT_NE(expectError([&] { video.finish(); }).find("no frames were appended"), std::string::npos);
}

TEST(VideoEncoderTest, AnAbandonedVideoLeavesNoFile) {
  ScratchDir dir;
  std::string path = dir.file("gone.mp4");
  {
    VideoEncoder video;
    video.open(path, 32, 32);
    FrameImage f = syntheticFrame(32, 32, 0);
    video.append(f.pixels());
    EXPECT_TRUE(std::filesystem::exists(path));
  }  // destroyed without finish()
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace ribfarm::video::test
