// bench_video_encode: frames per second of the video encoder on 600x400 frames (the thesis
// animation's size), for each codec, from pixels in memory (no image files read).
//   bench_video_encode [--frames N] [--width W --height H]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "video/VideoEncoder.h"

namespace video = ribfarm::video;

int main(int argc, char** argv) {
  CLI::App app{"bench_video_encode: video encoder frames per second"};
  int frames = 96, width = 600, height = 400;
  app.add_option("--frames", frames, "frames per video")->check(CLI::PositiveNumber);
  app.add_option("--width", width)->check(CLI::PositiveNumber);
  app.add_option("--height", height)->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  // A moving sky-like gradient over a textured ground: smooth and detailed parts both.
  std::vector<std::vector<uint8_t>> images(8, std::vector<uint8_t>(size_t(width) * size_t(height) * 3));
  for (size_t i = 0; i < images.size(); ++i) {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        uint8_t* p = &images[i][(size_t(y) * size_t(width) + size_t(x)) * 3];
        bool sky = y < height / 2;
        double n = std::sin(0.31 * x + 0.17 * y + double(i)) * std::sin(0.07 * x - 0.23 * y);
        p[0] = uint8_t(sky ? 60 + y * 80 / height : 120 + 40 * n);
        p[1] = uint8_t(sky ? 120 + y * 60 / height : 100 + 30 * n);
        p[2] = uint8_t(sky ? 230 - y * 40 / height : 70 + 20 * n);
      }
    }
  }
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bench_video_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::printf("%d frames of %dx%d, %ld cores\n%-22s %10s %10s\n", frames, width, height, sysconf(_SC_NPROCESSORS_ONLN), "codec", "frames/s",
              "MB");
  struct Case {
    const char* name;
    const char* file;
    video::Codec codec;
  };
  for (Case c : {Case{"h264 crf 16 medium", "h264.mp4", video::Codec::H264}, Case{"mjpeg qscale 2", "mjpeg.avi", video::Codec::Mjpeg},
                 Case{"ffv1 lossless", "ffv1.mkv", video::Codec::Ffv1}}) {
    std::string path = (dir / c.file).string();
    video::VideoOptions options;
    options.codec = c.codec;
    auto start = std::chrono::steady_clock::now();
    video::VideoEncoder encoder;
    encoder.open(path, width, height, options);
    for (int f = 0; f < frames; ++f) {
      encoder.append(video::Rgb8Pixels{width, height, images[size_t(f) % images.size()]});
    }
    encoder.finish();
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-22s %10.1f %10.2f\n", c.name, frames / seconds, double(std::filesystem::file_size(path)) / 1e6);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
