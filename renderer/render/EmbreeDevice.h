#pragma once
// The process's Embree device. One device serves every frame so that geometry built for one
// frame (StaticGeometryCache) can be used by the next, and so that Embree's thread pool and
// allocators are set up once.
#include <embree3/rtcore.h>

namespace ribfarm::render {

RTCDevice embreeDevice();

// A new scene as the renderer builds them: compact (RTC_SCENE_FLAG_COMPACT), so that its
// triangle leaves index the shapes' shared vertex buffers instead of holding copies of the
// vertices: about 38 bytes a triangle in Embree against 64 (docs/render-performance.md).
RTCScene newScene(RTCDevice device);

}  // namespace ribfarm::render
