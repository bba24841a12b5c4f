#pragma once
// The process's Embree device. One device serves every frame so that geometry built for one
// frame (StaticGeometryCache) can be used by the next, and so that Embree's thread pool and
// allocators are set up once.
#include <embree3/rtcore.h>

namespace ribfarm::render {

RTCDevice embreeDevice();

}  // namespace ribfarm::render
