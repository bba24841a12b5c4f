#pragma once
// What one camera ray sees: the surfaces along it shaded and composited front to back
// (opacity below one lets the ray go on), matte objects as holdouts.
#include <cstdint>

#include "Camera.h"
#include "RenderScene.h"

namespace ribfarm::render {

struct RaySample {
  Vec3f color;
  float alpha = 0;
  float depth = 0;  // camera-space z of the first surface; +infinity when nothing was hit
};

struct TraceCounters {
  uint64_t cameraRays = 0;  // including continuations through transparent surfaces
  uint64_t shadowRays = 0;
  uint64_t shadingPoints = 0;
};

RaySample traceCameraRay(const RenderScene& scene, Ray ray, TraceCounters& counters);

}  // namespace ribfarm::render
