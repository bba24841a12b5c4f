#pragma once
// The thesis animation as RIB: the static city in an archive (city.rib) and the animation
// (thesis.rib) whose frames each read that archive, so only the sky, sun and clouds change
// per frame: the thesis's static/dynamic split.
#include <cstdint>
#include <string>

#include "scenes/thesis/City.h"
#include "scenes/thesis/SkyDome.h"

namespace ribfarm::thesis {

struct SceneOptions {
  int frames = 48;
  double fps = 24;  // for the video; written into the animation as Option "user" "fps"
  SkyModel sky = SkyModel::Thesis;
  bool clouds = true;
  std::string outputDir = ".";
  int width = 600, height = 400;
  uint32_t seed = 2001;
  // The part of the day the frames cover, 0 sunrise .. 1 sunset (a single frame: dayStart).
  float dayStart = 0, dayEnd = 1;
};

struct SceneSummary {
  std::string archivePath, animationPath;
  int64_t polygons = 0, vertices = 0, meshes = 0;
};

// The camera of every frame: over the avenue south of the plaza, 24 m up, looking north at
// the main pyramid.
Camara thesisCamera();
// The time of day of frame `index` (0 based): dayStart for the first frame, dayEnd for the last.
float sunTime(const SceneOptions& options, int index);

// Writes both files through the RenderMan C API; returns where and how big.
SceneSummary writeThesisScene(const SceneOptions& options);

}  // namespace ribfarm::thesis
