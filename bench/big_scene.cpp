// bench_big_scene: frames of about ten million triangles rendered by ribrender as whole
// processes, with each render's wall time and peak memory (wait4). Goal: each fits in 4 GB.
//  - generated: a terrain of distinct triangles, 16 x 16 PointsPolygons tiles of quads, each
//    vertex's height its own (no two tiles alike);
//  - instanced: one tile of about a hundredth of the triangles (ObjectBegin), placed 10 x 10
//    times with ObjectInstance.
// Both are written through the RI C API as binary RIB (640 x 480, 2 x 2 samples, plastic under
// a distant light), then rendered with `ribrender -t THREADS`; ribrender's own summary line is
// printed beside the figures.
//   bench_big_scene [--triangles 10000000] [--threads 2] [--width 640] [--only generated|instanced]
//                   [--keep DIR]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/support/WholeProcess.h"
#include <ri.h>

namespace fs = std::filesystem;

namespace {

// The terrain's height at (x, y) of [-1, 1]^2: ridges at several scales, so that neighbouring
// triangles face different ways.
float height(float x, float y) {
  return 0.06f * std::sin(5.3f * x + 1.7f * y) * std::cos(4.1f * y - 0.6f * x) +
         0.015f * std::sin(37 * x + 3) * std::sin(41 * y) + 0.004f * std::sin(211 * x) * std::cos(197 * y);
}

// A q x q grid of quads over [x0, x0 + side] x [y0, y0 + side] as one PointsPolygons, heights
// from `height`: 2 q^2 triangles.
void tile(int q, float x0, float y0, float side) {
  const int n = q + 1;
  std::vector<RtFloat> P;
  P.reserve(size_t(n) * size_t(n) * 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = x0 + side * float(i) / float(q), y = y0 + side * float(j) / float(q);
      P.insert(P.end(), {x, y, height(x, y)});
    }
  std::vector<RtInt> nverts(size_t(q) * size_t(q), 4), verts;
  verts.reserve(4 * nverts.size());
  for (int j = 0; j < q; ++j)
    for (int i = 0; i < q; ++i) {
      const int a = j * n + i;
      verts.insert(verts.end(), {a, a + 1, a + n + 1, a + n});
    }
  RiPointsPolygons(RtInt(nverts.size()), nverts.data(), verts.data(), RI_P, P.data(), RI_NULL);
}

// The frame around `world` (which makes the geometry), its image named after the RIB: camera above the terrain looking down
// at it obliquely, one distant light.
template <class World>
void writeFrame(const fs::path& path, int width, const World& world) {
  const std::string image = path.stem().string() + ".tif";
  RtString format = "binary";  // for the contexts opened after it
  RiOption("rib", "format", &format, RI_NULL);
  RiBegin(path.c_str());
  RiDisplay(image.c_str(), RI_FILE, RI_RGBA, RI_NULL);
  RiFormat(width, width * 3 / 4, 1);
  RiPixelSamples(2, 2);
  RtFloat fov = 45;
  RiProjection(RI_PERSPECTIVE, RI_FOV, &fov, RI_NULL);
  RiTranslate(0, 0, 2.9f);
  RiRotate(-130, 1, 0, 0);
  RiWorldBegin();
  RtPoint from = {-1, 1, 2}, to = {0, 0, 0};
  RiLightSource(RI_DISTANTLIGHT, RI_FROM, from, RI_TO, to, RI_NULL);
  RtColor colour = {0.55f, 0.62f, 0.38f};
  RiColor(colour);
  RiSurface(RI_PLASTIC, RI_NULL);
  world();
  RiWorldEnd();
  RiEnd();
}

// ribrender's summary line ("ribrender: 1 frame, ...") from its output, or its last line.
std::string summaryLine(const fs::path& output) {
  std::ifstream in(output);
  std::string line, summary, last;
  while (std::getline(in, line)) {
    if (line.rfind("ribrender:", 0) == 0) summary = line;
    if (!line.empty()) last = line;
  }
  return summary.empty() ? last : summary;
}

struct Case {
  std::string name;
  long long triangles = 0;
  fs::path rib;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_big_scene: ten-million-triangle frames, generated and instanced, through ribrender"};
  long long triangles = 10'000'000;
  int threads = 2, width = 640;
  std::string only, keep;
  app.add_option("--triangles", triangles, "triangles in each frame (about)")->check(CLI::Range(1000LL, 1'000'000'000LL));
  app.add_option("-t,--threads", threads, "ribrender's threads")->check(CLI::PositiveNumber);
  app.add_option("--width", width, "image width (height 3/4 of it)")->check(CLI::Range(16, 8192));
  app.add_option("--only", only, "render only this case")->check(CLI::IsMember({"generated", "instanced"}));
  app.add_option("--keep", keep, "write the RIB files and images in this folder and keep them");
  CLI11_PARSE(app, argc, argv);

  const fs::path work = keep.empty() ? fs::temp_directory_path() / ("bench_big_scene_" + std::to_string(getpid())) : fs::path(keep);
  fs::create_directories(work);
  std::vector<Case> cases;

  if (only.empty() || only == "generated") {
    constexpr int kTiles = 16;
    const int q = int(std::ceil(std::sqrt(double(triangles) / (2.0 * kTiles * kTiles))));
    Case c{"generated", 2LL * q * q * kTiles * kTiles, work / "generated.rib"};
    writeFrame(c.rib, width, [&] {
      const float side = 2.f / kTiles;
      for (int b = 0; b < kTiles; ++b)
        for (int a = 0; a < kTiles; ++a) tile(q, -1 + side * float(a), -1 + side * float(b), side);
    });
    cases.push_back(c);
  }
  if (only.empty() || only == "instanced") {
    constexpr int kCopies = 10;  // on a side
    const int q = int(std::ceil(std::sqrt(double(triangles) / (2.0 * kCopies * kCopies))));
    Case c{"instanced", 2LL * q * q * kCopies * kCopies, work / "instanced.rib"};
    writeFrame(c.rib, width, [&] {
      const float side = 2.f / kCopies;
      RtObjectHandle object = RiObjectBegin();
      tile(q, -1, -1, side);
      RiObjectEnd();
      for (int b = 0; b < kCopies; ++b)
        for (int a = 0; a < kCopies; ++a) {
          RiAttributeBegin();
          RiTranslate(side * float(a), side * float(b), 0);
          RiObjectInstance(object);
          RiAttributeEnd();
        }
    });
    cases.push_back(c);
  }

  std::printf("%ld cores, ribrender -t %d, %dx%d, 2x2 samples, binary RIB\n\n", sysconf(_SC_NPROCESSORS_ONLN), threads, width,
              width * 3 / 4);
  std::printf("%-10s %12s %9s %10s %12s\n", "scene", "triangles", "RIB MB", "wall", "peak memory");
  for (const Case& c : cases) {
    const fs::path output = work / (c.name + ".log");
    const std::string ribName = c.rib.filename().string();
    // ribrender runs in the folder so that its image lands there.
    const fs::path previous = fs::current_path();
    fs::current_path(work);
    const ribfarm::bench::ProcessRun run = ribfarm::bench::runProcess({RIBFARM_RIBRENDER, "-t", std::to_string(threads), ribName}, output);
    fs::current_path(previous);
    std::printf("%-10s %12lld %9.0f %9.2fs %9.0f MB%s\n", c.name.c_str(), c.triangles, double(fs::file_size(c.rib)) / 1e6,
                run.seconds, run.peakMB, run.peakMB < 4096 ? "  (fits in 4 GB)" : "  (OVER 4 GB)");
    std::printf("           %s%s\n", summaryLine(output).c_str(),
                run.status == 0 ? "" : (" [exit " + std::to_string(run.status) + "]").c_str());
    std::fflush(stdout);
  }
  if (keep.empty()) fs::remove_all(work);
  return 0;
}
