// bench_thesis_frame: the time of one 600x400 thesis frame (88k polygons in ~540 meshes,
// luzdia shadows, the sky dome, 1 sample per pixel) with ribrender, for each sky model,
// beside the thesis's own table and the other ray tracer's figures on this class of frame.
// Each run renders every model in turn (and, with --baseline, the same frame with another
// ribrender right after), so the trapezoid/analytic ratios compare renders made moments apart
// on a shared machine; the medians over the runs are printed, with the command.
//   bench_thesis_frame [--runs N] [--threads N] [--clouds] [--time T] [--baseline RIBRENDER]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "scenes/thesis/ThesisScene.h"

namespace thesis = ribfarm::thesis;

namespace {

struct Timing {
  double wall = 0;       // the whole command (parse, build, render)
  double rendering = 0;  // ribrender's own "s rendering" (the scene build and the buckets)
  double bucketCpu = 0;  // ribrender's "s CPU in buckets"
  std::string report;    // ribrender's own last line (rays, memory)
};

// Renders the RIB with `ribrender` and reads its summary line.
Timing renderOnce(const std::string& ribrender, const std::string& rib, const std::string& outDir, int threads) {
  std::string command = ribrender + " -t " + std::to_string(threads) + " -o '" + outDir + "' '" + rib + "' 2>&1";
  auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  std::string text;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) text = buffer;  // keep the last line
  int status = pipe ? pclose(pipe) : -1;
  Timing t;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.report = text;
  // "ribrender: 1 frame, 0.81 s rendering (0.20 s CPU in buckets), ..."
  const size_t comma = text.find(", ");
  if (status != 0 || comma == std::string::npos ||
      std::sscanf(text.c_str() + comma, ", %lf s rendering (%lf s CPU in buckets)", &t.rendering, &t.bucketCpu) != 2)
    t.report = "FAILED: " + text;
  while (!t.report.empty() && t.report.back() == '\n') t.report.pop_back();
  return t;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Model {
  const char* name;
  thesis::SkyModel sky;
  std::string rib;
};

// One ribrender's renders of every model, run by run.
struct Series {
  std::string ribrender;
  std::vector<std::vector<Timing>> byModel;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_thesis_frame: one 600x400 thesis frame with ribrender, per sky model"};
  int runs = 5, threads = 0;
  bool clouds = false;
  float time = 0.5f;
  std::string baseline;
  app.add_option("--runs", runs, "renders per model; medians are reported")->check(CLI::PositiveNumber);
  app.add_option("-t,--threads", threads, "ribrender threads (0: every core)");
  app.add_flag("--clouds", clouds, "include the four nubes cloud spheres");
  app.add_option("--time", time, "time of day, 0 sunrise .. 1 sunset")->check(CLI::Range(0.f, 1.f));
  app.add_option("--baseline", baseline, "another ribrender (an earlier build) timed on the same frames, alternated");
  CLI11_PARSE(app, argc, argv);

  std::string commandLine;
  for (int i = 0; i < argc; ++i) commandLine += (i ? " " : "") + std::string(argv[i]);
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bench_thesis_" + std::to_string(getpid()));
  std::printf("command: %s\n", commandLine.c_str());
  std::printf("thesis frame: 600x400, PixelSamples 1 1, luzdia shadows, dome radius 2000%s, sun at t = %.2f, %ld cores, %d runs\n",
              clouds ? ", 4 nubes clouds" : "", time, sysconf(_SC_NPROCESSORS_ONLN), runs);
  std::vector<Model> models = {{"analytic", thesis::SkyModel::Thesis, {}},
                               {"trapezoid", thesis::SkyModel::Trapezoid, {}},
                               {"trapezoid-listing", thesis::SkyModel::TrapezoidListing, {}},
                               {"corrected", thesis::SkyModel::Corrected, {}}};
  for (Model& m : models) {
    thesis::SceneOptions options;
    options.frames = 1;
    options.sky = m.sky;
    options.clouds = clouds;
    options.outputDir = (dir / m.name).string();
    options.dayStart = options.dayEnd = time;
    m.rib = thesis::writeThesisScene(options).animationPath;
  }
  std::vector<Series> series = {{RIBFARM_RIBRENDER, {}}};
  if (!baseline.empty()) series.push_back({baseline, {}});
  for (Series& s : series) s.byModel.resize(models.size());
  for (int r = 0; r < runs; ++r)
    for (size_t m = 0; m < models.size(); ++m)
      for (Series& s : series) {
        const std::string out = (dir / models[m].name).string();
        s.byModel[m].push_back(renderOnce(s.ribrender, models[m].rib, out, threads));
      }

  for (const Series& s : series) {
    std::printf("\n%s\n%-18s %8s %11s %11s  %s\n", s.ribrender.c_str(), "sky", "wall s", "rendering s", "bucket CPU s",
                "ribrender (last run)");
    for (size_t m = 0; m < models.size(); ++m) {
      std::vector<double> wall, rendering, cpu;
      for (const Timing& t : s.byModel[m]) wall.push_back(t.wall), rendering.push_back(t.rendering), cpu.push_back(t.bucketCpu);
      std::printf("%-18s %8.3f %11.3f %11.3f  %s\n", models[m].name, median(wall), median(rendering), median(cpu),
                  s.byModel[m].back().report.c_str());
    }
    // Each run's ratio to the analytic render of the same run, then their median.
    for (size_t m = 1; m < models.size(); ++m) {
      std::vector<double> wall, rendering, cpu;
      for (int r = 0; r < runs; ++r) {
        const Timing& a = s.byModel[0][size_t(r)];
        const Timing& b = s.byModel[m][size_t(r)];
        wall.push_back(b.wall / a.wall);
        if (a.rendering > 0) rendering.push_back(b.rendering / a.rendering);
        if (a.bucketCpu > 0) cpu.push_back(b.bucketCpu / a.bucketCpu);
      }
      std::printf("%s / analytic: %.2fx rendering, %.2fx bucket CPU, %.2fx wall (median of the runs' ratios)\n", models[m].name,
                  median(rendering), median(cpu), median(wall));
    }
  }
  std::printf("\nthe thesis (2001), 600x400: analytic 210 s, trapezoid 990 s (AMD K6-2 450 MHz); 94 s and 840 s (SGI O2)\n");
  std::printf("another RenderMan ray tracer on this 2-core class of machine: analytic 0.8 s, trapezoid 30 s (6.4 GB)\n");
  std::filesystem::remove_all(dir);
  return 0;
}
