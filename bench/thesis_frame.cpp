// bench_thesis_frame: the time of one 600x400 thesis frame (88k polygons in ~540 meshes,
// luzdia shadows, the sky dome, 1 sample per pixel) with ribrender, for each sky model,
// beside the thesis's own table and the other ray tracer's figures on this class of frame.
//   bench_thesis_frame [--runs N] [--threads N] [--clouds] [--time T]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "scenes/thesis/ThesisScene.h"

namespace thesis = ribfarm::thesis;

namespace {

struct Timing {
  double seconds = 0;
  std::string report;  // ribrender's own last line (rays, memory)
};

// Renders the RIB with ribrender; wall time of the whole command (parse, build, render).
Timing renderOnce(const std::string& rib, const std::string& outDir, int threads) {
  std::string command = std::string(RIBFARM_RIBRENDER) + " -t " + std::to_string(threads) + " -o '" + outDir + "' '" + rib + "' 2>&1";
  auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  std::string text;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) text = buffer;  // keep the last line
  int status = pipe ? pclose(pipe) : -1;
  Timing t{std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), text};
  if (status != 0) t.report = "FAILED: " + text;
  while (!t.report.empty() && t.report.back() == '\n') t.report.pop_back();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_thesis_frame: one 600x400 thesis frame with ribrender, per sky model"};
  int runs = 3, threads = 0;
  bool clouds = false;
  float time = 0.5f;
  app.add_option("--runs", runs, "renders per model; the best is reported")->check(CLI::PositiveNumber);
  app.add_option("-t,--threads", threads, "ribrender threads (0: every core)");
  app.add_flag("--clouds", clouds, "include the four nubes cloud spheres");
  app.add_option("--time", time, "time of day, 0 sunrise .. 1 sunset")->check(CLI::Range(0.f, 1.f));
  CLI11_PARSE(app, argc, argv);

  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bench_thesis_" + std::to_string(getpid()));
  std::printf("thesis frame: 600x400, PixelSamples 1 1, luzdia shadows, dome radius 2000%s, sun at t = %.2f, %ld cores\n",
              clouds ? ", 4 nubes clouds" : "", time, sysconf(_SC_NPROCESSORS_ONLN));
  std::printf("%-10s %10s  %s\n", "sky", "best s", "ribrender");
  const std::pair<const char*, thesis::SkyModel> models[] = {
      {"analytic", thesis::SkyModel::Thesis}, {"trapezoid", thesis::SkyModel::Trapezoid}, {"corrected", thesis::SkyModel::Corrected}};
  for (auto [name, model] : models) {
    thesis::SceneOptions options;
    options.frames = 1;
    options.sky = model;
    options.clouds = clouds;
    options.outputDir = (dir / name).string();
    options.dayStart = options.dayEnd = time;
    thesis::SceneSummary scene = thesis::writeThesisScene(options);
    Timing best;
    for (int r = 0; r < runs; ++r) {
      Timing t = renderOnce(scene.animationPath, options.outputDir, threads);
      if (r == 0 || t.seconds < best.seconds) best = t;
    }
    std::printf("%-10s %10.3f  %s\n", name, best.seconds, best.report.c_str());
  }
  std::printf("\nthe thesis (2001), 600x400: analytic 210 s, trapezoid 990 s (AMD K6-2 450 MHz); 94 s and 840 s (SGI O2)\n");
  std::printf("another RenderMan ray tracer on this 2-core class of machine: analytic 0.8 s, trapezoid 30 s (6.4 GB)\n");
  std::filesystem::remove_all(dir);
  return 0;
}
