// Shading reuse on camera rays (renderer/render/ShadingCells.h) against per-sample shading, in
// one run: each scene rendered with Option "render" "shadingreuse" 0 and 1, at
// PixelSamples 1 and 4 x 4, alternated; the wall times (best of --runs), the shading points,
// their ratios, and the error of the reused image against the per-sample one (RMSE and largest
// difference of a colour channel, linear values).
//   bench_shading_reuse [--runs 3] [--threads 2] [--only NAME] [--samples 1 4]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/support/SceneFromRib.h"
#include "renderer/image/ImageDifference.h"
#include "renderer/render/FrameRenderer.h"

namespace render = ribfarm::render;
namespace image = ribfarm::image;
namespace bench = ribfarm::bench;

namespace {

struct Scene {
  std::string name, rib;
};

std::optional<std::string> readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A marble floor and a bicubic patch under two lights: noise-driven texture at every point.
std::string noisyScene() {
  return "Format 400 300 1\nProjection \"perspective\" \"fov\" 45\nTranslate 0 -0.5 5\nRotate -25 1 0 0\nWorldBegin\n"
         "LightSource \"distantlight\" 1 \"intensity\" 0.9 \"from\" [0 4 -3] \"to\" [0 0 0]\n"
         "LightSource \"ambientlight\" 2 \"intensity\" 0.15\n"
         "AttributeBegin\nSurface \"marmol_azul\"\nPolygon \"P\" [-3 0 -3 3 0 -3 3 0 3 -3 0 3]\nAttributeEnd\n"
         "AttributeBegin\nSurface \"plastic\"\nColor [0.8 0.3 0.2]\nTranslate 0 0.8 0\nRotate -90 1 0 0\n"
         "Patch \"bicubic\" \"P\" [-1 -1 0 -0.3 -1 1 0.3 -1 1 1 -1 0 -1 -0.3 1 -0.3 -0.3 2 0.3 -0.3 2 1 -0.3 1 "
         "-1 0.3 1 -0.3 0.3 2 0.3 0.3 2 1 0.3 1 -1 1 0 -0.3 1 1 0.3 1 1 1 1 0]\nAttributeEnd\nWorldEnd\n";
}

// `rib` with `options` before its WorldBegin (the last of each option given wins).
std::string withOptions(const std::string& rib, const std::string& options) {
  const size_t world = rib.find("WorldBegin");
  return world == std::string::npos ? options + rib : rib.substr(0, world) + options + rib.substr(world);
}

struct Measured {
  double seconds = 1e30;
  uint64_t shadingPoints = 0, cameraRays = 0;
  image::RenderedImage pixels;
};

void renderInto(const std::string& rib, int threads, Measured& m) {
  auto frame = bench::sceneFromRib(rib);
  render::RenderSettings settings;
  settings.threads = threads;
  render::RenderStats stats;
  auto im = render::renderFrame(*frame, settings, ribfarm::rib::printDiagnostic, &stats);
  if (!im) return;
  m.seconds = std::min(m.seconds, stats.seconds);
  m.shadingPoints = stats.shadingPoints;
  m.cameraRays = stats.cameraRays;
  m.pixels = std::move(*im);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("shading reuse against per-sample shading");
  int runs = 3, threads = 2;
  std::string only;
  std::vector<int> sampleCounts{1, 4};
  app.add_option("--runs", runs, "renders of each variant (best time kept)")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "render threads")->check(CLI::NonNegativeNumber);
  app.add_option("--only", only, "only the scenes whose name holds this");
  app.add_option("--samples", sampleCounts, "PixelSamples n n for each n given")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  std::vector<Scene> scenes;
  for (const char* name : {"Chair.rib", "Elephant.rib"})
    if (auto text = readFile(std::string(RIBFARM_SHARED_DIR) + "/ribs/ribtools/" + name)) scenes.push_back({name, *text});
    else std::fprintf(stderr, "%s not found under %s/ribs/ribtools: left out\n", name, RIBFARM_SHARED_DIR);
  scenes.push_back({"noisy (marble, patch)", noisyScene()});

  std::printf("| scene | PixelSamples | time off | time on | on/off | shading points off | on | off/on | RMSE | max diff |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Scene& scene : scenes)
    for (int samples : sampleCounts) {
      if (scene.name.find(only) == std::string::npos) continue;
      const std::string ps = "PixelSamples " + std::to_string(samples) + " " + std::to_string(samples) + "\n";
      const std::string off = withOptions(scene.rib, ps + "Option \"render\" \"float shadingreuse\" [0]\n");
      const std::string on = withOptions(scene.rib, ps + "Option \"render\" \"float shadingreuse\" [1]\n");
      Measured a, b;
      for (int r = 0; r < runs; ++r) {  // alternated, so that a change of load hits both
        renderInto(off, threads, a);
        renderInto(on, threads, b);
      }
      std::printf("| %s | %dx%d | %.3f s | %.3f s | %.2f | %llu | %llu | %.1f | %.5f | %.4f |\n", scene.name.c_str(), samples,
                  samples, a.seconds, b.seconds, b.seconds / a.seconds, (unsigned long long)a.shadingPoints,
                  (unsigned long long)b.shadingPoints, double(a.shadingPoints) / double(std::max<uint64_t>(1, b.shadingPoints)),
                  image::colourRootMeanSquareError(a.pixels, b.pixels), image::colourMaxDifference(a.pixels, b.pixels));
      std::fflush(stdout);
    }
  return 0;
}
