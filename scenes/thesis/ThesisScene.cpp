#include "scenes/thesis/ThesisScene.h"

#include <cstdio>
#include <filesystem>

#include "scenes/thesis/SunPath.h"
#include <ri.h>

namespace ribfarm::thesis {
namespace {

constexpr float kFieldOfView = 55;

void writeArchive(const std::string& path, const City& city) {
  RiBegin(path.c_str());
  RiArchiveRecord(RI_COMMENT, "ribfarm thesis city: %lld polygons, %lld vertices, %zu PointsPolygons meshes",
                  static_cast<long long>(city.polygonCount()), static_cast<long long>(city.vertexCount()), city.meshes.size());
  emitCity(city);
  RiEnd();
}

void writeFrame(const SceneOptions& options, const Camara& camera, int index) {
  int number = index + 1;
  SunState sun = sunAt(sunTime(options, index));
  RiFrameBegin(number);
  char display[64];
  std::snprintf(display, sizeof display, "thesis.%04d.tif", number);
  RiDisplay(display, RI_FILE, RI_RGB, RI_NULL);
  RiFormat(options.width, options.height, 1);
  // Narrower than the thesis's default 90 degrees, so the main pyramid fills the frame.
  RtFloat fov = kFieldOfView;
  RiProjection(RI_PERSPECTIVE, RI_FOV, &fov, RI_NULL);
  RiPixelSamples(1, 1);
  RiShadingRate(4);
  camera.place();
  RiWorldBegin();
  // Sky light: bluish at noon, warm at dawn and dusk; it casts no shadows (declared before
  // shadows are turned on).
  RtFloat ambient = 0.22f;
  RtColor skyLight = {0.78f + 0.22f * sun.warmth, 0.85f - 0.15f * sun.warmth, 1.0f - 0.45f * sun.warmth};
  RiLightSource(RI_AMBIENTLIGHT, RI_INTENSITY, &ambient, RI_LIGHTCOLOR, skyLight, RI_NULL);
  // BMRT traces shadows only for lights declared after this attribute.
  RtString on = const_cast<char*>("on");
  RiAttribute("light", "uniform string shadows", &on, RI_NULL);
  RtFloat intensity = 1;
  RtColor sunColor = {sun.lightColor[0], sun.lightColor[1], sun.lightColor[2]};
  RtPoint sol = {sun.sol.x, sun.sol.y, sun.sol.z};
  RiLightSource("luzdia", "uniform float intensity", &intensity, "uniform color lightcolor", sunColor, "uniform point sol", sol, RI_NULL);
  emitSkyDome(camera, options.sky, sun.domeColor);
  if (options.clouds) emitClouds(index);
  RiReadArchive("city.rib", nullptr, RI_NULL);
  RiWorldEnd();
  RiFrameEnd();
}

}  // namespace

Camara thesisCamera() { return Camara({-45, -160, 24}, {45, 300, -4}); }

float sunTime(const SceneOptions& options, int index) {
  if (options.frames <= 1) return options.dayStart;
  return options.dayStart + (options.dayEnd - options.dayStart) * float(index) / float(options.frames - 1);
}

SceneSummary writeThesisScene(const SceneOptions& options) {
  std::filesystem::create_directories(options.outputDir);
  SceneSummary summary;
  summary.archivePath = (std::filesystem::path(options.outputDir) / "city.rib").string();
  summary.animationPath = (std::filesystem::path(options.outputDir) / "thesis.rib").string();
  City city = buildCity(options.seed);
  summary.polygons = city.polygonCount();
  summary.vertices = city.vertexCount();
  summary.meshes = int64_t(city.meshes.size());
  writeArchive(summary.archivePath, city);

  RiBegin(summary.animationPath.c_str());
  RiArchiveRecord(RI_COMMENT, "ribfarm thesis animation: %d frames at %g fps, sunrise to sunset", options.frames, options.fps);
  RtFloat fps = RtFloat(options.fps);
  RiOption("user", "uniform float fps", &fps, RI_NULL);
  Camara camera = thesisCamera();
  for (int i = 0; i < options.frames; ++i) writeFrame(options, camera, i);
  RiEnd();
  return summary;
}

}  // namespace ribfarm::thesis
