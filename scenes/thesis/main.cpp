// thesis-scene: writes the thesis animation (thesis.rib) and its static city (city.rib).
//   thesis-scene [-o DIR] [--frames N] [--fps N] [--sky thesis|trapezoid|corrected]
//                [--no-clouds] [--resolution W H] [--seed N] [--day T] [--day-end T]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>

#include "renderer/cli/CommandLine.h"
#include "scenes/thesis/ThesisScene.h"

namespace thesis = ribfarm::thesis;

int main(int argc, char** argv) {
  CLI::App app{"thesis-scene: the thesis's open-air city under a moving sun, as RIB"};
  thesis::SceneOptions options;
  std::vector<int> resolution;
  bool noClouds = false;
  const std::map<std::string, thesis::SkyModel> models = {
      {"thesis", thesis::SkyModel::Thesis}, {"trapezoid", thesis::SkyModel::Trapezoid}, {"corrected", thesis::SkyModel::Corrected},
      {"trapezoid-listing", thesis::SkyModel::TrapezoidListing}};
  app.add_option("-o,--output-dir", options.outputDir, "directory for thesis.rib and city.rib")->capture_default_str();
  app.add_option("--frames", options.frames, "frames from sunrise to sunset")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--fps", options.fps, "frames per second of the video")->check(CLI::Range(0.001, 1000.0))->capture_default_str();
  app.add_option("--sky", options.sky,
                 "sky model: thesis (cielo, analytic as listed), trapezoid (cielo_trapecio, the dome's steps), trapezoid-listing "
                 "(cielo_trapecio, the listing's step defaults), corrected (cielo, model \"exact\")")
      ->transform(CLI::CheckedTransformer(models, CLI::ignore_case));
  app.add_flag("--no-clouds", noClouds, "leave out the nubes cloud spheres");
  app.add_option("--resolution", resolution, "image size instead of 600 400")->expected(2)->check(CLI::Range(1, 16384));
  app.add_option("--seed", options.seed, "seed of the city's layout")->capture_default_str();
  app.add_option("--day", options.dayStart, "time of day of the first frame, 0 sunrise .. 1 sunset")->check(CLI::Range(0.f, 1.f))->capture_default_str();
  app.add_option("--day-end", options.dayEnd, "time of day of the last frame")->check(CLI::Range(0.f, 1.f))->capture_default_str();
  if (auto code = ribfarm::cli::parse(app, argc, argv)) return *code;
  options.clouds = !noClouds;
  if (!resolution.empty()) {
    options.width = resolution[0];
    options.height = resolution[1];
  }
  thesis::SceneSummary s = thesis::writeThesisScene(options);
  std::printf("%s: %lld polygons in %lld PointsPolygons meshes, %lld vertices\n", s.archivePath.c_str(),
              static_cast<long long>(s.polygons), static_cast<long long>(s.meshes), static_cast<long long>(s.vertices));
  std::printf("%s: %d frames at %g fps, %dx%d\n", s.animationPath.c_str(), options.frames, options.fps, options.width, options.height);
  return 0;
}
