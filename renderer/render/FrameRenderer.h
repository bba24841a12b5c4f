#pragma once
// Renders one frame into a filtered image. The image is cut into buckets rendered in
// parallel; every pixel is the filter-weighted average of the samples of all pixels within
// the filter's reach, and each sample depends only on (frame, pixel, sample index), so the
// result is bit-identical for any thread count, bucket size or crop window.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>

#include "renderer/image/RenderedImage.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/state/FrameScene.h"

namespace ribfarm::shading {
class ShaderFinder;
}

namespace ribfarm::render {

struct RenderSettings {
  int threads = 0;      // 0: every core
  int bucketSize = 32;
  std::optional<std::array<float, 4>> crop;  // overrides CropWindow (xmin xmax ymin ymax)
  // Called from the render threads after each bucket with (buckets done, buckets in all).
  std::function<void(int, int)> onBucketDone;
  // Finds the shaders the RIB names; null: the shading language's (the search path, then the
  // shaders built into the renderer).
  const shading::ShaderFinder* shaders = nullptr;
  // Once it reads true, the buckets not begun are skipped and renderFrame returns no image: a
  // worker told to stop gives up the frame within a bucket's time.
  const std::atomic<bool>* cancel = nullptr;
};

struct RenderStats {
  double seconds = 0;       // everything: scene build, rays, filtering
  double buildSeconds = 0;  // of which building the Embree scene
  double prepassSeconds = 0;  // ... and filling the irradiance caches (IrradiancePrepass.h)
  uint64_t irradianceRecords = 0;  // the records it made
  uint64_t seededIrradianceRecords = 0;  // ... and those it read from cache files
  double bucketCpuSeconds = 0;  // CPU time of the threads inside buckets (rays, shading, filtering)
  uint64_t cameraRays = 0;
  uint64_t shadowRays = 0;
  uint64_t shadingPoints = 0;
  uint64_t samples = 0;
};

// nullopt, after reporting why, when the frame cannot be rendered (singular camera, bad filter).
std::optional<image::RenderedImage> renderFrame(const state::FrameScene& frame, const RenderSettings& settings,
                                         const rib::DiagnosticSink& sink, RenderStats* stats = nullptr);

}  // namespace ribfarm::render
