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

// Prints the table and writes sky-image-accuracy.csv into dir, and from it
// sky-image-accuracy.png (bench/plots/sky_image_accuracy.py); false (after a message) when
// the CSV cannot be written.
bool runSkyImageAccuracy(const std::filesystem::path& dir, const SkyImageOptions& options);

}  // namespace ribfarm::bench
