#pragma once
// Fills a frame's irradiance caches (FrameShading::irradianceCache, occlusionCache) before
// its buckets render, from camera rays through a fixed grid over the whole image: the same
// records on every host, whatever part of the frame (crop window, farm bucket) it renders
// and however many threads it uses. The grid is walked coarse to fine (every 32nd pixel,
// then every 16th ... every 2nd); the rays of one level are shaded against the records of
// the levels before it, and a gather its cache cannot interpolate makes a record. Each
// level's records are added after the level, in the grid's order, so no record depends on
// which thread finished first. The buckets then only read the caches: a gather they cannot
// interpolate computes its own record's value, from its point's hash, and keeps nothing.
// The frame's cache files (FrameShading::cacheSeedFiles, cacheSaveFiles) are read before the
// grid, seeding the caches so that a gather they already interpolate is not made again, and
// written after it. Seeded with the file the same frame saved, the grid makes no record (each
// gather that made one finds it), so the buckets read the very records they would have
// computed, in the same order: the same pixels, bit for bit.
#include <cstdint>

#include "renderer/render/Camera.h"
#include "renderer/render/RenderScene.h"

namespace ribfarm::render {

struct PrepassStats {
  uint64_t rays = 0;     // camera rays of the grid
  uint64_t records = 0;  // records made (irradiance and occlusion)
  uint64_t seeded = 0;   // records read from the cache files
};

// Runs on the calling thread's task arena. Does nothing for a scene whose objects do not
// gather from the cache (FrameShading::gathersFromCache). A seed file that is there but cannot
// be read is an error through `sink` naming it, and its records are not used; a missing one
// a warning (none where the frame also saves to it: its first render); a save file that
// cannot be written an error.
PrepassStats fillIrradianceCaches(RenderScene& scene, const Camera& camera, int frameNumber, int xResolution, int yResolution,
                                  const rib::DiagnosticSink& sink);

}  // namespace ribfarm::render
