#include "FrameRenderer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>

#include "Camera.h"
#include "EmbreeDevice.h"
#include "Integrator.h"
#include "PixelFilter.h"
#include "RenderScene.h"
#include "SampleHash.h"

namespace ribfarm::render {
namespace {

void report(const rib::DiagnosticSink& sink, rib::ErrorCode code, std::string_view request, std::string message) {
  rib::report(sink, {}, request, code, rib::Severity::Error, std::move(message));
}

// The calling thread's CPU time: bucket work measured apart from time lost to other processes.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct CameraSample {
  float x, y;  // raster position
  RaySample value;
};

}  // namespace

std::array<int, 2> cropPixels(float from, float to, int resolution) {
  auto edge = [&](float f) { return std::clamp(int(std::ceil(float(resolution) * f - 0.5f)), 0, resolution); };
  return {edge(from), edge(to)};
}

std::optional<RenderedImage> renderFrame(const state::FrameScene& frame, const RenderSettings& settings,
                                         const rib::DiagnosticSink& sink, RenderStats* stats) {
  auto start = std::chrono::steady_clock::now();
  const state::Options& o = frame.options;
  std::string why;
  auto camera = Camera::fromScene(frame, &why);
  if (!camera) {
    report(sink, rib::ErrorCode::Math, "WorldBegin", why + "; frame " + std::to_string(frame.frameNumber) + " not rendered");
    return std::nullopt;
  }
  auto filter = PixelFilter::named(o.pixelFilter, o.filterXWidth, o.filterYWidth);
  if (!filter) {
    report(sink, rib::ErrorCode::BadToken, "PixelFilter", "unknown filter \"" + o.pixelFilter + "\"; gaussian 2 2 used");
    filter = PixelFilter::named("gaussian", 2, 2);
  }
  std::array<float, 4> crop = settings.crop ? *settings.crop : o.cropWindow;
  // Plain ints, not structured bindings: the bucket lambdas capture them (clang 14 cannot).
  const std::array<int, 2> xRange = cropPixels(crop[0], crop[1], o.xResolution);
  const std::array<int, 2> yRange = cropPixels(crop[2], crop[3], o.yResolution);
  const int x0 = xRange[0], x1 = xRange[1], y0 = yRange[0], y1 = yRange[1];

  RenderScene scene(embreeDevice(), frame, sink);
  const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  RenderedImage image;
  image.fullWidth = o.xResolution;
  image.fullHeight = o.yResolution;
  image.x0 = x0;
  image.y0 = y0;
  image.width = x1 - x0;
  image.height = y1 - y0;
  image.rgba.assign(size_t(image.width) * size_t(image.height) * 4, 0.f);
  image.depth.assign(size_t(image.width) * size_t(image.height), std::numeric_limits<float>::infinity());

  const int xs = std::max(1, int(std::lround(o.xSamples))), ys = std::max(1, int(std::lround(o.ySamples)));
  const int perPixel = xs * ys;
  // Pixels whose samples can reach a pixel centre through the filter.
  const int reachX = std::max(0, int(std::ceil(filter->xRadius() - 0.5f)));
  const int reachY = std::max(0, int(std::ceil(filter->yRadius() - 0.5f)));
  const bool lens = camera->hasDepthOfField(), moving = o.shutterClose > o.shutterOpen && (scene.moving() || camera->moving());
  std::atomic<uint64_t> cameraRays{0}, shadowRays{0}, shadingPoints{0}, samples{0}, bucketCpuNanoseconds{0};

  auto renderBucket = [&](int bx0, int bx1, int by0, int by1) {
    const double cpuStart = threadCpuSeconds();
    // Samples of the bucket and of the border its filter reaches (computed again by the
    // neighbouring bucket: identical values, which is what makes buckets independent).
    const int sx0 = bx0 - reachX, sx1 = bx1 + reachX, sy0 = by0 - reachY, sy1 = by1 + reachY;
    const int sw = sx1 - sx0;
    std::vector<CameraSample> buffer(size_t(sw) * size_t(sy1 - sy0) * size_t(perPixel));
    TraceCounters counters;
    CameraRayTracer tracer(scene, counters);
    for (int py = sy0; py < sy1; ++py)
      for (int px = sx0; px < sx1; ++px)
        for (int k = 0, row = 0, column = 0; k < perPixel; ++k, column = column + 1 < xs ? column + 1 : (++row, 0)) {
          const SampleKey key{frame.frameNumber, px, py, uint32_t(k)};
          uint64_t seed = key.seed();
          float rx = float(px) + (float(column) + sample1D(seed, kPixelX)) / float(xs);
          float ry = float(py) + (float(row) + sample1D(seed, kPixelY)) / float(ys);
          // Lens and time samples only when the scene has depth of field or moves.
          // Each stratified over the pixel's samples (a Latin hypercube with the pixel grid).
          const uint64_t pixelSeed = lens || moving ? SampleKey{frame.frameNumber, px, py, ~0u}.seed() : 0;
          const uint32_t n = uint32_t(perPixel);
          float time = moving ? stratified1D(pixelSeed, seed, uint32_t(k), n, kTime) : 0.f;
          Ray ray = lens ? camera->generate(rx, ry, stratified1D(pixelSeed, seed, uint32_t(k), n, kLensU),
                                            stratified1D(pixelSeed, seed, uint32_t(k), n, kLensV), time)
                         : camera->generate(rx, ry, 0, 0, time);
          CameraSample& cs = buffer[(size_t(py - sy0) * size_t(sw) + size_t(px - sx0)) * size_t(perPixel) + size_t(k)];
          cs.x = rx;
          cs.y = ry;
          cs.value = tracer.trace(ray, key);
        }
    for (int y = by0; y < by1; ++y)
      for (int x = bx0; x < bx1; ++x) {
        float sum[4] = {0, 0, 0, 0}, weight = 0;
        float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
        for (int py = y - reachY; py <= y + reachY; ++py)
          for (int px = x - reachX; px <= x + reachX; ++px)
            for (int k = 0; k < perPixel; ++k) {
              const CameraSample& cs = buffer[(size_t(py - sy0) * size_t(sw) + size_t(px - sx0)) * size_t(perPixel) + size_t(k)];
              float w = (*filter)(cs.x - cx, cs.y - cy);
              if (w == 0) continue;
              sum[0] += w * cs.value.color.x;
              sum[1] += w * cs.value.color.y;
              sum[2] += w * cs.value.color.z;
              sum[3] += w * cs.value.alpha;
              weight += w;
            }
        size_t at = size_t(y - y0) * size_t(image.width) + size_t(x - x0);
        for (int c = 0; c < 4; ++c) image.rgba[at * 4 + size_t(c)] = weight != 0 ? sum[c] / weight : 0.f;
        // Depth is not filtered: the nearest surface among the pixel's own samples.
        float z = std::numeric_limits<float>::infinity();
        for (int k = 0; k < perPixel; ++k)
          z = std::fmin(z, buffer[(size_t(y - sy0) * size_t(sw) + size_t(x - sx0)) * size_t(perPixel) + size_t(k)].value.depth);
        image.depth[at] = z;
      }
    cameraRays += counters.cameraRays;
    shadowRays += counters.shadowRays;
    shadingPoints += counters.shadingPoints;
    samples += buffer.size();
    bucketCpuNanoseconds += uint64_t(std::llround((threadCpuSeconds() - cpuStart) * 1e9));
  };

  // Buckets of exactly bucketSize pixels (smaller at the window's right and bottom edges).
  const int bucket = std::max(1, settings.bucketSize);
  const int columns = (image.width + bucket - 1) / bucket, rowsOfBuckets = (image.height + bucket - 1) / bucket;
  tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
  std::atomic<int> bucketsDone{0};
  arena.execute([&] {
    tbb::parallel_for(0, columns * rowsOfBuckets, [&](int b) {
      int bx = x0 + (b % columns) * bucket, by = y0 + (b / columns) * bucket;
      renderBucket(bx, std::min(bx + bucket, x1), by, std::min(by + bucket, y1));
      if (settings.onBucketDone) settings.onBucketDone(++bucketsDone, columns * rowsOfBuckets);
    });
  });
  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->buildSeconds = buildSeconds;
    stats->cameraRays = cameraRays;
    stats->shadowRays = shadowRays;
    stats->shadingPoints = shadingPoints;
    stats->samples = samples;
    stats->bucketCpuSeconds = double(bucketCpuNanoseconds) * 1e-9;
  }
  return image;
}

}  // namespace ribfarm::render
