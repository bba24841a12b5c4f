#pragma once
// One frame's pixels as the encoder takes them, top row first, rows tightly packed: 8-bit
// RGB (what frame files hold) or float RGBA (what the renderer produces, premultiplied, so
// dropping alpha composites over black). Views only; the caller keeps the pixels alive.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ribfarm::video {

struct Rgb8Pixels {
  int width = 0, height = 0;
  std::span<const uint8_t> rgb;  // width * height * 3
};

struct RgbaFloatPixels {
  int width = 0, height = 0;
  std::span<const float> rgba;  // width * height * 4, display values in [0, 1]
};

// A frame image read from a file, owning its pixels.
struct FrameImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  Rgb8Pixels pixels() const { return {width, height, rgb}; }
};

// Reads an image file through OpenImageIO as 8-bit RGB: grey is spread to RGB, alpha and any
// further channels are dropped. Throws VideoError "PATH: reading the frame: ..." on failure.
FrameImage readFrameImage(const std::string& path);

}  // namespace ribfarm::video
