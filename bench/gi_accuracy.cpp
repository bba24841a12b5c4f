// The irradiance cache's error against render time on the Cornell box (scenes/cornell): the
// indirect light of BMRT's indirect light, gathered at every camera sample (brute force, 16
// to 256 rays) or interpolated from the cache (maxerror 0.4 to 0.05, 64 or 256 rays a
// record, with Ward and Heckbert's gradients and without), each against a brute-force reference of the same scene with `--reference-rays`
// rays a sample. Every render has the same camera and area-light samples (they depend on the
// pixel and sample number alone), so the direct light's noise is the same in all of them and
// the differences are the indirect light's. The reference gathers at every camera sample
// with a record's stratified directions, drawn from a hash of the point (maxerror 1e-6: no
// record is ever close enough to another point), not from random() as the brute-force rows
// do, so its rays are not theirs; its own noise is estimated from a second reference with
// half the rays (the RMSE between them is sqrt(3) times the reference's). Prints a table and
// writes gi-accuracy.csv, the cached picture gi-cornell.png and, from the CSV, the plot
// gi-accuracy.png (bench/plots/gi_accuracy.py).
//   bench_gi_accuracy [-o DIR] [--size 96] [--samples 1] [--reference-rays 1024] [--threads N]
// docs/gi-accuracy.md was made with `bench_gi_accuracy -o docs` (Release build).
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
#include "tests/support/CornellBox.h"

using namespace ribfarm;

namespace {

struct Setting {
  std::string family;  // "brute force", "cache, N rays" or "cache, N rays, no gradients"
  float maxError = 0;
  int rays = 0;
  bool gradients = true;
};

struct Result {
  image::RenderedImage image;
  double seconds = 0, prepassSeconds = 0;
  uint64_t records = 0;
};

std::string attributes(const Setting& s) {
  return "Attribute \"indirect\" \"maxerror\" [" + std::to_string(s.maxError) + "] \"nsamples\" [" + std::to_string(s.rays) +
         "] \"gradients\" [" + (s.gradients ? "1" : "0") + "]\n";
}

Result renderScene(const std::string& rib, int threads) {
  auto quiet = [](const rib::Diagnostic& d) {
    if (d.severity >= rib::Severity::Warning) std::fprintf(stderr, "%s\n", d.format().c_str());
  };
  Result r;
  std::shared_ptr<const state::FrameScene> frame = bench::sceneFromRib(rib, quiet);
  if (!frame) return r;
  render::RenderSettings settings;
  settings.threads = threads;
  render::RenderStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  auto image = render::renderFrame(*frame, settings, quiet, &stats);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.prepassSeconds = stats.prepassSeconds;
  r.records = stats.irradianceRecords;
  if (image) r.image = std::move(*image);
  return r;
}

void writePicture(const image::RenderedImage& im, const std::string& path) {
  OIIO::ImageBuf linear(OIIO::ImageSpec(im.width, im.height, 4, OIIO::TypeDesc::FLOAT), const_cast<float*>(im.rgba.data()));
  OIIO::ImageBuf srgb = OIIO::ImageBufAlgo::colorconvert(linear, "linear", "sRGB");
  srgb.write(path, OIIO::TypeDesc::UINT8);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"the irradiance cache's error against render time on the Cornell box"};
  std::string out = "out/gi-accuracy";
  int size = 96, samples = 1, referenceRays = 1024, threads = 0;
  app.add_option("-o,--out", out, "folder for gi-accuracy.csv, gi-accuracy.png and gi-cornell.png");
  app.add_option("--size", size, "image width and height");
  app.add_option("--samples", samples, "PixelSamples n x n");
  app.add_option("--reference-rays", referenceRays, "brute-force rays a camera sample of the reference");
  app.add_option("--threads", threads, "render threads (0: every core)");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(out);
  auto scene = [&](const Setting& s) { return test::cornellBox(RIBFARM_SOURCE_DIR, size, samples, "", attributes(s)); };

  constexpr float kEveryPoint = 1e-6f;  // a maxerror no other point meets: every camera sample gathers
  const Result reference = renderScene(scene({"reference", kEveryPoint, referenceRays}), threads);
  const Result half = renderScene(scene({"reference", kEveryPoint, referenceRays / 2}), threads);
  if (reference.image.rgba.empty() || half.image.rgba.size() != reference.image.rgba.size()) return 1;
  const double referenceNoise = image::colourRootMeanSquareError(half.image, reference.image) / std::sqrt(3.0);
  std::printf("reference, %d stratified rays a sample: %.2f s; its RMSE, from one of %d rays: %.5f\n", referenceRays,
              reference.seconds, referenceRays / 2, referenceNoise);

  std::vector<Setting> settings;
  for (int rays : {16, 64, 256}) settings.push_back({"brute force", 0, rays});
  for (bool gradients : {true, false})
    for (int rays : {64, 256})
      for (float e : {0.4f, 0.2f, 0.1f, 0.05f})
        settings.push_back({"cache, " + std::to_string(rays) + " rays" + (gradients ? "" : ", no gradients"), e, rays, gradients});

  std::printf("%-30s %8s %6s %9s %9s %9s %10s %8s\n", "method", "maxerror", "rays", "seconds", "prepass", "records", "RMSE",
              "PSNR");
  std::ofstream csv(out + "/gi-accuracy.csv");
  csv << "method,maxerror,rays,seconds,prepass_seconds,records,rmse_linear_rgb,psnr_db\n";
  csv << "\"reference noise (estimated)\"," << 0 << "," << referenceRays << "," << reference.seconds << "," << reference.prepassSeconds
      << "," << reference.records << "," << referenceNoise << "," << 20 * std::log10(1 / referenceNoise) << "\n";
  for (const Setting& s : settings) {
    const Result r = renderScene(scene(s), threads);
    if (r.image.rgba.size() != reference.image.rgba.size()) return 1;
    const double e = image::colourRootMeanSquareError(r.image, reference.image), psnr = e > 0 ? 20 * std::log10(1 / e) : INFINITY;
    std::printf("%-30s %8.2f %6d %9.3f %9.3f %9llu %10.5f %8.2f\n", s.family.c_str(), s.maxError, s.rays, r.seconds,
                r.prepassSeconds, static_cast<unsigned long long>(r.records), e, psnr);
    csv << '"' << s.family << "\"," << s.maxError << "," << s.rays << "," << r.seconds << "," << r.prepassSeconds << "," << r.records
        << "," << e << "," << psnr << "\n";
    if (s.family == "cache, 256 rays" && s.maxError == 0.1f) writePicture(r.image, out + "/gi-cornell.png");
  }
  csv.close();
  std::printf("wrote %s/gi-accuracy.csv and gi-cornell.png\n", out.c_str());
  bench::drawPlot("gi_accuracy", out + "/gi-accuracy.csv", out + "/gi-accuracy.png", {"--size", std::to_string(size)});
  return 0;
}
