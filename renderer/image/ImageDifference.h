#pragma once
// How far apart two renders of the same window are: the peak signal-to-noise ratio over every
// channel, each clamped to [0, 1] (peak 1), in dB; infinite for identical pixels, 0 for images
// of different sizes.
#include "renderer/image/RenderedImage.h"

namespace ribfarm::image {

double peakSignalToNoise(const RenderedImage& a, const RenderedImage& b);
// The root mean square of the colour channels' differences (alpha left out), unclamped linear
// values: the error of a render against a reference. 0 for empty images.
double colourRootMeanSquareError(const RenderedImage& a, const RenderedImage& b);
// The largest difference of a colour channel (alpha left out), unclamped; 0 for empty images.
double colourMaxDifference(const RenderedImage& a, const RenderedImage& b);

}  // namespace ribfarm::image
