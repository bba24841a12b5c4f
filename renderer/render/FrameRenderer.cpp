#include "renderer/render/FrameRenderer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>

#include "renderer/render/Camera.h"
#include "renderer/render/CameraSampler.h"
#include "renderer/render/DepthFilter.h"
#include "renderer/image/CropWindow.h"
#include "renderer/render/EmbreeDevice.h"
#include "renderer/render/ImagerPass.h"
#include "renderer/render/IrradiancePrepass.h"
#include "renderer/slexec/LanguageShaders.h"
#include "renderer/render/Integrator.h"
#include "renderer/core/PixelFilter.h"
#include "renderer/render/RenderScene.h"
#include "renderer/core/SampleHash.h"

namespace ribfarm::render {

using core::PixelFilter;

namespace {

// Camera rays traced together, at least a row of a bucket's samples: their first hits are
// shaded in batches of up to slexec's 64 points by shader.
constexpr size_t kRaysPerTrace = 256;

void report(const rib::DiagnosticSink& sink, rib::ErrorCode code, std::string_view request, std::string message) {
  rib::report(sink, {}, request, code, rib::Severity::Error, std::move(message));
}

// The calling thread's CPU time: bucket work measured apart from time lost to other processes.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// A bucket's samples: those of pixels [sx0, sx0 + sw) of rows from sy0, perPixel each, sample
// k of pixel (px, py) at ((py - sy0) * sw + px - sx0) * perPixel + k.
struct BucketSamples {
  int sx0, sy0, sw, perPixel;
  int reachX, reachY;  // pixels whose samples reach a pixel centre through the filter
  const SamplePosition* positions;
  const RaySample* values;
};

// Whether every sample of a pixel weighs one and no other sample reaches it: the box filter
// one pixel wide (the commonest with one sample a pixel). Samples lie in [px, px + 1], which
// the box's support [-0.5, 0.5] about the centre holds whole.
bool averagesOwnSamples(const PixelFilter& filter) {
  return filter.kind() == core::FilterKind::Box && filter.xRadius() == 0.5f && filter.yRadius() == 0.5f;
}

// A pixel's depth from its own samples' (depths are never NaN).
float pixelDepth(DepthFilter filter, std::span<const RaySample> own) {
  float z = filter == DepthFilter::Max ? -std::numeric_limits<float>::infinity() : filter == DepthFilter::Average ? 0.f
                                                                                   : std::numeric_limits<float>::infinity();
  for (const RaySample& v : own) switch (filter) {
      case DepthFilter::Min: z = std::min(z, v.depth); break;
      case DepthFilter::Max: z = std::max(z, v.depth); break;
      case DepthFilter::Average: z += v.depth; break;
      case DepthFilter::Midpoint: z = std::min(z, std::isfinite(v.behind) ? (v.depth + v.behind) / 2 : v.depth); break;
    }
  return filter == DepthFilter::Average ? z / float(own.size()) : z;
}

// Pixels [bx0, bx1) x [by0, by1) of `image` from the samples: each the filter-weighted mean of
// the samples within the filter's reach, and the depth of its own samples by `depthFilter`. With
// kAverage (averagesOwnSamples()), the plain mean of its own samples, without weighing them:
// the same sums, so the same bits. Otherwise a sample's weight joins its x term about the
// pixel's centre, computed once for the bucket's pixel column, and its y term, once for the
// pixel row (PixelFilter::weight()); kSeparable is filter.separable().
template <bool kAverage, bool kSeparable>
void filterBucket(const PixelFilter& filter, DepthFilter depthFilter, const BucketSamples b, int bx0, int bx1, int by0, int by1,
                  image::RenderedImage& image) {
  const size_t perPixel = size_t(b.perPixel), rowSamples = size_t(b.sw) * perPixel;
  const size_t rows = size_t(2 * b.reachY + 1), reached = size_t(2 * b.reachX + 1) * perPixel;
  const size_t bw = size_t(bx1 - bx0), sampleRows = size_t(by1 - by0) + size_t(2 * b.reachY);
  // xTerms[(x * sampleRows + r) * reached + i]: the x term about the centre of the bucket's
  // pixel column x of the i-th sample it reaches in sample row r (left to right, as the pass
  // adds them), so that a pixel's rows lie together; yTerms[j * rowSamples + i]: the y term of
  // sample i of the j-th sample row the pixel row reaches; joined: a pixel's joined terms.
  std::unique_ptr<float[]> xTerms, yTerms, joined;
  if constexpr (!kAverage) {
    xTerms = std::make_unique_for_overwrite<float[]>(bw * sampleRows * reached);
    yTerms = std::make_unique_for_overwrite<float[]>(rows * rowSamples);
    joined = std::make_unique_for_overwrite<float[]>(rows * reached);
    for (size_t x = 0; x < bw; ++x) {
      const float cx = float(bx0 + int(x)) + 0.5f;
      for (size_t r = 0; r < sampleRows; ++r) {
        const SamplePosition* from = b.positions + r * rowSamples + x * perPixel;  // column x - reachX on
        float* out = &xTerms[(x * sampleRows + r) * reached];
        for (size_t i = 0; i < reached; ++i) out[i] = filter.xTerm(from[i].x - cx);
      }
    }
  }
  const size_t width = size_t(image.width);
  for (int y = by0; y < by1; ++y) {
    float* rgba = &image.rgba[size_t(y - image.y0) * width * 4];
    float* depth = &image.depth[size_t(y - image.y0) * width];
    const size_t firstRow = size_t(y - b.reachY - b.sy0);
    if constexpr (!kAverage) {
      const float cy = float(y) + 0.5f;
      for (size_t j = 0; j < rows; ++j) {
        const SamplePosition* row = b.positions + (firstRow + j) * rowSamples;
        for (size_t i = 0; i < rowSamples; ++i) yTerms[j * rowSamples + i] = filter.yTerm(row[i].y - cy);
      }
    }
    for (int x = bx0; x < bx1; ++x) {
      float sum[4] = {0, 0, 0, 0}, weight = 0;
      const RaySample* own = &b.values[(size_t(y - b.sy0) * size_t(b.sw) + size_t(x - b.sx0)) * perPixel];
      auto add = [&](float w, const RaySample& v) {
        sum[0] += w * v.color.x;
        sum[1] += w * v.color.y;
        sum[2] += w * v.color.z;
        sum[3] += w * v.alpha;
        weight += w;
      };
      if constexpr (kAverage) {
        for (size_t k = 0; k < perPixel; ++k) add(1.f, own[k]);
      } else {
        // The samples of the pixels the filter reaches, row by row, each row left to right.
        const size_t column = size_t(x - bx0);
        const float* xt = &xTerms[(column * sampleRows + firstRow) * reached];
        for (size_t j = 0; j < rows; ++j) {
          const float* yt = &yTerms[j * rowSamples + column * perPixel];
          for (size_t i = 0; i < reached; ++i) joined[j * reached + i] = filter.joined<kSeparable>(xt[j * reached + i], yt[i]);
        }
        for (size_t j = 0; j < rows; ++j) {
          const RaySample* v = &b.values[(firstRow + j) * rowSamples + column * perPixel];
          for (size_t i = 0; i < reached; ++i)
            if (const float w = filter.weight<kSeparable>(joined[j * reached + i]); w != 0) add(w, v[i]);
        }
      }
      float* out = &rgba[size_t(x - image.x0) * 4];
      // x / 1 is x: a box filter's lone sample needs no division.
      for (int c = 0; c < 4; ++c) out[c] = weight == 1 ? sum[c] : weight != 0 ? sum[c] / weight : 0.f;
      depth[x - image.x0] = pixelDepth(depthFilter, std::span(own, perPixel));
    }
  }
}

}  // namespace

std::optional<image::RenderedImage> renderFrame(const state::FrameScene& frame, const RenderSettings& settings,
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
  std::string unknownDepthFilter;
  std::optional<DepthFilter> depthFilter = depthFilterOf(o, &unknownDepthFilter);
  if (!depthFilter) {
    rib::report(sink, {}, "Hider", rib::ErrorCode::BadToken, rib::Severity::Warning,
                "unknown depthfilter \"" + unknownDepthFilter + "\" (min, max, average or midpoint); min used");
    depthFilter = DepthFilter::Min;
  }
  std::array<float, 4> crop = settings.crop ? *settings.crop : o.cropWindow;
  // Plain ints, not structured bindings: the bucket lambdas capture them (clang 14 cannot).
  const std::array<int, 2> xRange = image::cropPixels(crop[0], crop[1], o.xResolution);
  const std::array<int, 2> yRange = image::cropPixels(crop[2], crop[3], o.yResolution);
  const int x0 = xRange[0], x1 = xRange[1], y0 = yRange[0], y1 = yRange[1];

  RenderScene scene(embreeDevice(), frame, sink, settings.shaders ? *settings.shaders : slexec::languageShaders(),
                    settings.cancel);
  const ImagerPass imager(frame, scene.shading(), sink);
  const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  image::RenderedImage image;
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
  const bool averages = averagesOwnSamples(*filter);
  const bool lens = camera->hasDepthOfField(), moving = o.shutterClose > o.shutterOpen && (scene.moving() || camera->moving());
  const CameraSampler sampler(*camera, frame.frameNumber, xs, ys, lens, moving);
  // Shading reuse needs the cells' rays to be camera rays like the samples' (ShadingCells.h).
  ShadingReuse reuse;
  if (!lens && !moving && shadingReuseOption(o))
    reuse = {true, &*camera, perPixel, frame.frameNumber, scene.shading().pixelSize(), scene.shading().perspective()};
  std::atomic<uint64_t> cameraRays{0}, shadowRays{0}, shadingPoints{0}, samples{0}, bucketCpuNanoseconds{0};

  auto renderBucket = [&](int bx0, int bx1, int by0, int by1) {
    const double cpuStart = threadCpuSeconds();
    // Samples of the bucket and of the border its filter reaches (computed again by the
    // neighbouring bucket: identical values, which is what makes buckets independent).
    const int sx0 = bx0 - reachX, sx1 = bx1 + reachX, sy0 = by0 - reachY, sy1 = by1 + reachY;
    const int sw = sx1 - sx0;
    const size_t rowSamples = size_t(sw) * size_t(perPixel), count = rowSamples * size_t(sy1 - sy0);
    // Sample i of pixel (px, py) is at ((py - sy0) * sw + px - sx0) * perPixel + i.
    std::vector<SamplePosition> positions(count);
    std::vector<RaySample> values(count);
    TraceCounters counters;
    CameraRayTracer tracer(scene, counters, reuse);
    // Rows of the bucket's samples a few at a time, so that shaders get batches of a size
    // they run well at (a 16-pixel row with one sample each is 16 points): the rays are made,
    // then traced together.
    const int rowsPerTrace = int(std::max<size_t>(1, kRaysPerTrace / rowSamples));
    std::vector<CameraRay> rays(rowSamples * size_t(rowsPerTrace));
    for (int py = sy0; py < sy1; py += rowsPerTrace) {
      const int rows = std::min(rowsPerTrace, sy1 - py);
      const size_t start = size_t(py - sy0) * rowSamples;
      for (int r = 0; r < rows; ++r)
        sampler.row(py + r, sx0, sx1, std::span(rays).subspan(size_t(r) * rowSamples, rowSamples), &positions[start + size_t(r) * rowSamples]);
      const size_t traced = size_t(rows) * rowSamples;
      tracer.trace(std::span(rays).first(traced), std::span(values).subspan(start, traced));
      if (*depthFilter == DepthFilter::Midpoint) tracer.findSurfacesBehind(std::span(rays).first(traced), std::span(values).subspan(start, traced));
    }
    (averages                ? filterBucket<true, true>
     : filter->separable() ? filterBucket<false, true>
                           : filterBucket<false, false>)(
        *filter, *depthFilter, {sx0, sy0, sw, perPixel, reachX, reachY, positions.data(), values.data()}, bx0, bx1, by0, by1, image);
    if (imager) imager.run(bx0, bx1, by0, by1, image);
    cameraRays += counters.cameraRays;
    shadowRays += counters.shadowRays;
    shadingPoints += counters.shadingPoints;
    samples += count;
    bucketCpuNanoseconds += uint64_t(std::llround((threadCpuSeconds() - cpuStart) * 1e9));
  };

  // Buckets of exactly bucketSize pixels (smaller at the window's right and bottom edges).
  const int bucket = std::max(1, settings.bucketSize);
  const int columns = (image.width + bucket - 1) / bucket, rowsOfBuckets = (image.height + bucket - 1) / bucket;
  tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
  std::atomic<int> bucketsDone{0};
  PrepassStats prepass;
  double prepassSeconds = 0;
  arena.execute([&] {
    const auto prepassStart = std::chrono::steady_clock::now();
    prepass = fillIrradianceCaches(scene, *camera, frame.frameNumber, o.xResolution, o.yResolution, sink);
    if (prepass.rays > 0) prepassSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - prepassStart).count();
    tbb::parallel_for(0, columns * rowsOfBuckets, [&](int b) {
      if (settings.cancel && settings.cancel->load(std::memory_order_relaxed)) return;
      int bx = x0 + (b % columns) * bucket, by = y0 + (b / columns) * bucket;
      renderBucket(bx, std::min(bx + bucket, x1), by, std::min(by + bucket, y1));
      if (settings.onBucketDone) settings.onBucketDone(++bucketsDone, columns * rowsOfBuckets);
    });
  });
  if (settings.cancel && settings.cancel->load()) return std::nullopt;
  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->buildSeconds = buildSeconds;
    stats->prepassSeconds = prepassSeconds;
    stats->irradianceRecords = prepass.records;
    stats->seededIrradianceRecords = prepass.seeded;
    stats->cameraRays = cameraRays;
    stats->shadowRays = shadowRays;
    stats->shadingPoints = shadingPoints;
    stats->samples = samples;
    stats->bucketCpuSeconds = double(bucketCpuNanoseconds) * 1e-9;
  }
  return image;
}

}  // namespace ribfarm::render
