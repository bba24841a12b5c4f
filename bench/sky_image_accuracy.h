#pragma once
// The image-level half of bench_sky_accuracy: the thesis sky test frame (600x400, the thesis
// camera under the dome) rendered per optical-depth method against a reference image.
#include <filesystem>
#include <string>

namespace ribfarm::bench {

struct SkyImageOptions {
  int width = 600, height = 400;
  int seeds = 16;  // for the jittered trapezoid
};

// Prints the table and writes sky-image-accuracy.csv and sky-image-accuracy.png into dir;
// false (after a message) when a file cannot be written.
bool runSkyImageAccuracy(const std::filesystem::path& dir, const SkyImageOptions& options);

}  // namespace ribfarm::bench
