// ribrender: renders every frame of a RIB file (or standard input) to the files its Display
// requests name, the way prman and rendrib users expect.
//   ribrender [-t N] [--frames 1-20,25] [--crop x0 x1 y0 y1] [--bucket N] [--progress] [-o DIR] FILE|-
#include <CLI/CLI.hpp>
#include <sys/resource.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/imageio/ImageModule.h"
#include "renderer/cli/CommandLine.h"
#include "renderer/render/FrameRenderer.h"
#include "renderer/image/FrameSelection.h"
#include "renderer/state/GraphicsState.h"
#include "renderer/display/ImageWriter.h"
#include "renderer/ribrender/ProgressBar.h"
#include "renderer/rib/RequestTee.h"
#include "renderer/shading/Texture.h"
#include "renderer/rib/RibReader.h"
#include "renderer/rib/Validator.h"

namespace rib = ribfarm::rib;
namespace render = ribfarm::render;
namespace image = ribfarm::image;
namespace display = ribfarm::display;
namespace cli = ribfarm::cli;

namespace {

// A crop window the renderer can take: each edge in 0..1, min below max on both axes.
bool validCrop(const std::vector<float>& c) {
  for (float v : c)
    if (!(v >= 0 && v <= 1)) return false;
  return c[0] < c[1] && c[2] < c[3];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ribrender: render the frames of a RenderMan RIB file"};
  std::string input = "-", frames, outputDir;
  int threads = 0, bucket = 32;
  std::vector<float> crop;
  bool progress = false;
  app.add_option("file", input, "RIB file, or - for standard input");
  app.add_option("-t,--threads", threads, "render threads (default: every core)")->check(CLI::NonNegativeNumber);
  app.add_option("--frames", frames, "frames to render, e.g. 1-20,25");
  // Exactly four values, so the file may follow them.
  app.add_option("--crop", crop, "crop window xmin xmax ymin ymax, overriding CropWindow")->expected(4)->allow_extra_args(false);
  app.add_option("--bucket", bucket, "bucket size in pixels")->check(CLI::Range(1, 4096));
  app.add_flag("--progress", progress, "show a progress bar with the time left (on a terminal), then each file written");
  app.add_option("-o,--output-dir", outputDir, "directory for relative display names");
  if (auto code = cli::parse(app, argc, argv)) return *code;
#if RIBFARM_SANITIZED
  // The test builds load the image module now, before the render threads start: loaded later,
  // from a process with threads, its libraries' thread-local storage is what LeakSanitizer
  // (LLVM 15, glibc 2.36) misreads at exit and crashes on. Other builds load it when a
  // render first needs it (a texture, a map, a file other than a colour TIFF).
  ribfarm::imageio::imageLibrary();
#endif

  auto selection = frames.empty() ? image::FrameSelection::all() : image::FrameSelection::parse(frames);
  if (!selection) {
    std::fprintf(stderr, "ribrender: --frames \"%s\" is not a list of frames like 1-20,25\n", frames.c_str());
    return cli::kExitUsage;
  }
  if (!crop.empty() && !validCrop(crop)) {
    std::fprintf(stderr, "ribrender: --crop %g %g %g %g is not a crop window: give xmin xmax ymin ymax, each in 0..1, "
                 "min below max, like --crop 0.25 0.75 0.25 0.75\n", crop[0], crop[1], crop[2], crop[3]);
    return cli::kExitUsage;
  }
  if (!outputDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(outputDir, ec);
    if (ec) {
      std::fprintf(stderr, "ribrender: -o %s: cannot make the directory: %s\n", outputDir.c_str(), ec.message().c_str());
      return cli::kExitUsage;
    }
  }
  render::RenderSettings settings;
  settings.threads = threads;
  settings.bucketSize = bucket;
  if (!crop.empty()) settings.crop = std::array<float, 4>{crop[0], crop[1], crop[2], crop[3]};

  size_t errors = 0;
  auto sink = [&](const rib::Diagnostic& d) {
    if (d.severity >= rib::Severity::Error) ++errors;
    rib::printDiagnostic(d);
  };
  int rendered = 0, framesInFile = 0, selected = 0;
  render::RenderStats total;
  ribfarm::ribrender::ProgressBar bar(stderr);
  if (progress && isatty(STDERR_FILENO)) settings.onBucketDone = [&](int done, int all) { bar.update(done, all); };
  // Frames render as the reader completes them, so a stream is rendered while it arrives.
  auto onFrame = [&](std::shared_ptr<const ribfarm::state::FrameScene> frame) {
    ++framesInFile;
    if (!selection->contains(frame->frameNumber)) return;
    ++selected;
    if (!display::prepareDisplays(*frame, outputDir, sink)) return;
    render::RenderStats stats;
    bar.start("frame " + std::to_string(frame->frameNumber));
    auto image = render::renderFrame(*frame, settings, sink, &stats);
    if (!image) return;
    // Rows quantized on the threads the frame rendered with.
    std::vector<std::string> files;
    const auto inParallel = [](int height, const std::function<void(int, int)>& quantize) {
      tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) { quantize(rows.begin(), rows.end()); });
    };
    tbb::task_arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic)
        .execute([&] { files = display::writeDisplays(*frame, *image, {outputDir, stats.seconds, inParallel}, sink); });
    for (const std::string& f : files) ribfarm::shading::forgetTextureFile(f);  // a later frame may read it
    ++rendered;
    total.seconds += stats.seconds;
    total.bucketCpuSeconds += stats.bucketCpuSeconds;
    total.cameraRays += stats.cameraRays;
    total.shadowRays += stats.shadowRays;
    total.shadingPoints += stats.shadingPoints;
    total.samples += stats.samples;
    if (progress)
      for (const auto& f : files) std::fprintf(stderr, "frame %d: %s (%.2f s)\n", frame->frameNumber, f.c_str(), stats.seconds);
  };
  rib::Validator validator(sink);
  ribfarm::state::GraphicsState state(onFrame, sink);
  ribfarm::shading::TextureMaker textures(sink);
  rib::RequestTee both({&validator, &state, &textures});
  rib::RibReader reader(both, sink);
  state.setStopCallback([&] { reader.stop(); });
  reader.readFile(input);
  state.finish();

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::fprintf(stderr,
               "ribrender: %d frame%s, %.2f s rendering (%.2f s CPU in buckets), %llu camera rays, %llu shadow rays, "
               "%llu shading points, %.1f MB peak memory\n",
               rendered, rendered == 1 ? "" : "s", total.seconds, total.bucketCpuSeconds, static_cast<unsigned long long>(total.cameraRays),
               static_cast<unsigned long long>(total.shadowRays), static_cast<unsigned long long>(total.shadingPoints),
               double(usage.ru_maxrss) / 1024.0);
  if (selected == 0 && framesInFile > 0) {
    std::fprintf(stderr, "ribrender: --frames %s selects none of the %d frame%s of %s\n", frames.c_str(), framesInFile,
                 framesInFile == 1 ? "" : "s", input.c_str());
    return cli::kExitUsage;
  }
  return errors == 0 ? cli::kExitOk : cli::kExitFailed;
}
