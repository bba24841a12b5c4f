#pragma once
// What one camera ray sees: the surfaces along it shaded (displacement as bump where the
// surface was not displaced already, surface, atmosphere) and composited front to back
// (opacity below one lets the ray go on), matte objects as holdouts; and, for the shaders, trace() rays and BMRT-style shadow rays.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "renderer/core/SampleHash.h"
#include "renderer/render/Camera.h"
#include "renderer/render/RenderScene.h"
#include "renderer/render/ShadingCells.h"
#include "renderer/shading/ShadingContext.h"

namespace ribfarm::render {

struct RaySample {
  Vec3f color;
  float alpha = 0;
  float depth = 0;  // camera-space z of the first surface; +infinity when nothing was hit
  float behind = std::numeric_limits<float>::infinity();  // of the next surface (findSurfacesBehind)
};

struct TraceCounters {
  uint64_t cameraRays = 0;  // including continuations through transparent surfaces
  uint64_t shadowRays = 0;
  uint64_t shadingPoints = 0;
  uint64_t tracedRays = 0;  // trace() rays of shaders (reflection, refraction)
};

// A camera sample to trace: its ray, and its key (shaders' random() and area-light samples
// derive from the key only).
struct CameraRay {
  Ray ray;
  core::SampleKey key;
  float rx = 0, ry = 0;  // its raster position (the shading cell it falls in)
  shading::GatherRecords* records = nullptr;  // an irradiance pre-pass's: where its gathers' records go
};

// Traces the camera rays of one thread (a bucket at a time). A batch of rays is intersected
// first, in a loop that does nothing else, and shaded afterwards: Embree's traversal then
// runs back to back as in a bare loop, and shading works on hits already in memory. Each ray
// is still intersected on its own (rtcIntersect1), so its hit does not depend on the batch.
// It keeps the hits and shading globals of the rays in flight from one sample to the next
// rather than clearing them per ray: with what a constant shader reads, clearing them cost
// more than completing the hit. With `reuse` on, first hits on the surfaces that allow it take
// their shading from ShadingRate cells (ShadingCells.h), each shaded once per tracer.
class CameraRayTracer {
 public:
  CameraRayTracer(const RenderScene& scene, TraceCounters& counters, const ShadingReuse& reuse = {});
  ~CameraRayTracer();
  CameraRayTracer(const CameraRayTracer&) = delete;
  CameraRayTracer& operator=(const CameraRayTracer&) = delete;

  // out[i] is what rays[i] sees; the spans have the same length.
  void trace(std::span<const CameraRay> rays, std::span<RaySample> out);
  // out[i].behind for rays traced into out: the depth of the nearest surface past the first
  // (the midpoint depth filter's second surface).
  void findSurfacesBehind(std::span<const CameraRay> rays, std::span<RaySample> out);

 private:
  class SceneTracer;
  std::unique_ptr<SceneTracer> tracer_;
  std::vector<RTCRayHit> firstHits_;
};

}  // namespace ribfarm::render
