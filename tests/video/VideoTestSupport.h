#pragma once
// What the video tests share: synthetic frames with known content, a scratch directory of
// this test's own, ffprobe's view of a file, decoding every frame back with libavcodec, PSNR.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "video/FramePixels.h"

namespace ribfarm::video::test {

// Frame `index` of a sequence: gradients that move with the index, and the index written
// as 8 blocks along the top (so a swapped or dropped frame shows).
FrameImage syntheticFrame(int width, int height, int index);

// A directory unique to this test and process, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

// Writes an 8-bit RGB image file (format from the extension) through OpenImageIO.
void writeImage(const std::string& path, const FrameImage& image);

struct Probe {
  std::string codec, pixelFormat, frameRate, colorSpace, colorPrimaries, colorTransfer, colorRange;
  int width = 0, height = 0, frames = 0;
  double duration = 0;  // the container's, seconds
};
// ffprobe -count_frames on the first video stream; fails the test if ffprobe does.
Probe probe(const std::string& path);

// Every frame of the file, decoded and converted to 8-bit RGB at the coded size.
std::vector<FrameImage> decodeVideo(const std::string& path);

// Peak signal-to-noise ratio in dB over the region of `source` (the decoded frame may be
// padded beyond it); infinity for identical pixels.
double psnr(const FrameImage& source, const FrameImage& decoded);

}  // namespace ribfarm::video::test
