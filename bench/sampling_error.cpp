// Image error against render time for PixelSamples 1x1 .. 8x8 on a scene that needs every
// kind of sampling ribrender does: depth of field, motion blur and an area light (soft
// shadows), beside a point-sampled distant light. The reference is the same scene at 16x16.
// Prints a table and writes sampling-error.csv and the reference picture sampling-reference.png
// into the output folder, and from the CSV the plot sampling-error.png
// (bench/plots/sampling_error.py).
//   bench_sampling_error [-o DIR] [--width 240] [--height 160] [--threads N]
#include <CLI/CLI.hpp>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/support/PlotScript.h"
#include "bench/support/SceneFromRib.h"
#include "renderer/image/ImageDifference.h"
#include "renderer/render/FrameRenderer.h"
#include "renderer/rib/RibReader.h"
#include "renderer/state/GraphicsState.h"

using namespace ribfarm;

namespace {

std::string scene(int width, int height, int samples) {
  std::string s = "Format " + std::to_string(width) + " " + std::to_string(height) + " 1\n";
  s += "PixelSamples " + std::to_string(samples) + " " + std::to_string(samples) + "\n";
  s += R"(PixelFilter "gaussian" 2 2
Projection "perspective" "fov" [45]
DepthOfField 2.8 0.6 6
Shutter 0 1
Translate 0 -0.6 6
Rotate -20 1 0 0
WorldBegin
  Attribute "light" "shadows" ["on"]
  LightSource "distantlight" 1 "from" [-2 4 -3] "to" [0 0 0] "intensity" [0.5]
  LightSource "ambientlight" 2 "intensity" [0.08]
  AttributeBegin
    Translate 1.5 3 -1
    AreaLightSource "arealight" 3 "intensity" [6]
    Surface "constant"
    Disk 0 0.8 360
  AttributeEnd
  Illuminate 3 1
  Surface "matte"
  AttributeBegin
    Color [0.7 0.7 0.7]
    Polygon "P" [-6 0 -6  6 0 -6  6 0 8  -6 0 8]
  AttributeEnd
  AttributeBegin
    Color [0.9 0.3 0.2]
    Translate -1.2 0.7 0
    Sphere 0.7 -0.7 0.7 360
  AttributeEnd
  AttributeBegin
    Color [0.2 0.5 0.9]
    MotionBegin [0 1]
      Translate 0.4 0.5 -1.5
      Translate 1.4 0.5 -1.5
    MotionEnd
    Sphere 0.5 -0.5 0.5 360
  AttributeEnd
  AttributeBegin
    Color [0.3 0.8 0.3]
    Translate 0.8 0.4 2.5
    Sphere 0.4 -0.4 0.4 360
  AttributeEnd
WorldEnd
)";
  return s;
}

struct Result {
  image::RenderedImage image;
  double seconds = 0;
  uint64_t rays = 0;
};

Result renderScene(const std::string& rib, int threads) {
  auto quiet = [](const rib::Diagnostic& d) {
    if (d.severity >= rib::Severity::Error) std::fprintf(stderr, "%s\n", d.format().c_str());
  };
  std::shared_ptr<const state::FrameScene> frame = bench::sceneFromRib(rib, quiet);
  Result r;
  if (!frame) return r;
  render::RenderSettings settings;
  settings.threads = threads;
  render::RenderStats stats;
  auto t0 = std::chrono::steady_clock::now();
  auto image = render::renderFrame(*frame, settings, quiet, &stats);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (image) r.image = std::move(*image);
  r.rays = stats.cameraRays + stats.shadowRays;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ribrender's sampling error against render time"};
  std::string out = "out/sampling-error";
  int width = 240, height = 160, threads = 0;
  app.add_option("-o,--out", out, "folder for sampling-error.csv and sampling-error.png");
  app.add_option("--width", width);
  app.add_option("--height", height);
  app.add_option("--threads", threads, "render threads (0: every core)");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(out);

  Result reference = renderScene(scene(width, height, 16), threads);
  if (reference.image.rgba.empty()) return 1;
  std::printf("reference 16x16: %.2f s, %.2f Mrays\n", reference.seconds, reference.rays / 1e6);
  {  // the reference picture, for the report
    const auto& im = reference.image;
    OIIO::ImageBuf linear(OIIO::ImageSpec(im.width, im.height, 4, OIIO::TypeDesc::FLOAT), const_cast<float*>(im.rgba.data()));
    OIIO::ImageBuf srgb = OIIO::ImageBufAlgo::colorconvert(linear, "linear", "sRGB");
    srgb.write(out + "/sampling-reference.png", OIIO::TypeDesc::UINT8);
  }
  std::printf("%-8s %10s %12s %12s %14s\n", "samples", "seconds", "Mrays", "RMSE", "RMSE*sqrt(t)");
  std::ofstream csv(out + "/sampling-error.csv");
  csv << "pixel_samples,samples_per_pixel,seconds,rays,rmse_linear_rgb\n";
  for (int n = 1; n <= 8; ++n) {
    Result r = renderScene(scene(width, height, n), threads);
    if (r.image.rgba.size() != reference.image.rgba.size()) return 1;
    double e = image::colourRootMeanSquareError(r.image, reference.image);
    std::printf("%dx%-6d %10.3f %12.2f %12.5f %14.5f\n", n, n, r.seconds, r.rays / 1e6, e, e * std::sqrt(r.seconds));
    csv << n << "x" << n << "," << n * n << "," << r.seconds << "," << r.rays << "," << e << "\n";
  }
  csv.close();
  std::printf("wrote %s/sampling-error.csv\n", out.c_str());
  bench::drawPlot("sampling_error", out + "/sampling-error.csv", out + "/sampling-error.png",
                  {"--size", std::to_string(width) + "x" + std::to_string(height)});
  return 0;
}
