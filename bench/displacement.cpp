// What true displacement costs: a dented sphere, polygon mesh cube and subdivision mesh cube
// on a floor under a shadowed light, each rendered with its surface displaced and again with
// the same shader as bump only (Attribute "displacement" "bumponly"), in turns, each line the
// median of the runs: the whole frame, the scene build within it (where the surface is diced
// and displaced) and the CPU time in buckets.
//   bench_displacement [--width 640] [--height 480] [--runs 3] [--threads 0]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "bench/support/TimedRender.h"
#include "renderer/render/FrameRenderer.h"

namespace render = ribfarm::render;
namespace fs = std::filesystem;


namespace {

// The dented primitives: a sphere, and a cube of side 1.4 as a polygon mesh and as a subdivision mesh.
const char* const kCubePoints = "\"P\" [-0.7 -0.7 -0.7  0.7 -0.7 -0.7  -0.7 0.7 -0.7  0.7 0.7 -0.7  -0.7 -0.7 0.7  0.7 -0.7 0.7  "
                                "-0.7 0.7 0.7  0.7 0.7 0.7]\n";
const char* const kCubeFaces = "[4 4 4 4 4 4] [0 2 3 1  4 5 7 6  0 4 6 2  1 3 7 5  0 1 5 4  2 6 7 3] ";
struct Case {
  const char* name;
  std::string primitive;
};
std::vector<Case> cases() {
  return {{"sphere", "Sphere 1 -1 1 360\n"},
          {"polygon cube", std::string("Rotate 30 0 1 0\nPointsPolygons ") + kCubeFaces + kCubePoints},
          {"subdivision cube", std::string("Rotate 30 0 1 0\nScale 1.5 1.5 1.5\nSubdivisionMesh \"catmull-clark\" ") + kCubeFaces +
                                   "[] [] [] [] " + kCubePoints}};
}

std::string scene(int w, int h, const std::string& shaders, bool bumpOnly, const std::string& primitive) {
  return "Option \"searchpath\" \"shader\" [\"" + shaders + ":&\"]\nFormat " + std::to_string(w) + " " + std::to_string(h) +
         " 1\nPixelSamples 2 2\nProjection \"perspective\" \"fov\" 40\nTranslate 0 -0.3 4\nRotate -20 1 0 0\nWorldBegin\n"
         "Attribute \"light\" \"shadows\" \"on\"\nLightSource \"ambientlight\" 1 \"intensity\" 0.2\n"
         "LightSource \"distantlight\" 2 \"from\" [1 2 -2] \"to\" [0 0 0] \"intensity\" 0.9\n"
         "AttributeBegin\nAttribute \"displacementbound\" \"sphere\" [0.1]\n" +
         std::string(bumpOnly ? "Attribute \"displacement\" \"bumponly\" [1]\n" : "") +
         "Color [0.8 0.3 0.1]\nSurface \"plastic\"\nDisplacement \"dents\"\n" + primitive + "AttributeEnd\n"
         "Surface \"matte\"\nPolygon \"P\" [-5 -1 -5  5 -1 -5  5 -1 5  -5 -1 5]\nWorldEnd\n";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("true displacement against bump mapping");
  int width = 640, height = 480, runs = 3, threads = 0;
  app.add_option("--width", width);
  app.add_option("--height", height);
  app.add_option("--runs", runs)->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "render threads (0: every core)");
  CLI11_PARSE(app, argc, argv);

  const fs::path dir = fs::temp_directory_path() / ("ribfarm-bench-displacement-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "dents.sl") << "displacement dents(float Km = 0.05) {\n"
                                     "  P += Km * (noise(P * 6) - 0.5) * normalize(N);\n  N = calculatenormal(P);\n}\n";
  std::printf("displaced against bump only, %dx%d, 2x2 samples, median of %d runs in turns\n", width, height, runs);
  std::printf("  %-30s %9s %9s %12s\n", "surface", "seconds", "build s", "bucket CPU s");
  for (const Case& c : cases()) {
    std::vector<double> seconds[2], build[2], cpu[2];
    for (int r = 0; r < runs; ++r)
      for (int bump = 0; bump < 2; ++bump) {
        const ribfarm::bench::TimedRender t =
            ribfarm::bench::timedRender(scene(width, height, dir.string(), bump == 1, c.primitive), threads);
        seconds[bump].push_back(t.seconds);
        build[bump].push_back(t.stats.buildSeconds);
        cpu[bump].push_back(t.stats.bucketCpuSeconds);
      }
    const char* names[2] = {"displaced", "bump only"};
    for (int k = 0; k < 2; ++k)
      std::printf("  %-30s %9.3f %9.3f %12.3f\n", (std::string(c.name) + ", " + names[k]).c_str(), median(seconds[k]),
                  median(build[k]), median(cpu[k]));
    std::printf("  %s: displaced / bump only %.2f (frame), build +%.3f s\n", c.name, median(seconds[0]) / median(seconds[1]),
                median(build[0]) - median(build[1]));
  }
  fs::remove_all(dir);
  return 0;
}
