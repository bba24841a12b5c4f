#include "renderer/render/IrradiancePrepass.h"

#include <tbb/parallel_for.h>

#include <filesystem>
#include <vector>

#include "renderer/render/Integrator.h"
#include "renderer/shading/IrradianceCacheFile.h"

namespace ribfarm::render {
namespace {

constexpr int kCoarsestSpacing = 32, kFinestSpacing = 2;
// The sample numbers of the grid's rays (apart from every camera sample's and the imager's).
constexpr uint32_t kPrepassSample = 0xfffd0000u;

void fail(const rib::DiagnosticSink& sink, rib::ErrorCode code, rib::Severity severity, std::string message) {
  rib::report(sink, {}, "WorldEnd", code, severity, std::move(message));
}

uint64_t seed(shading::FrameShading& shading, const rib::DiagnosticSink& sink) {
  uint64_t seeded = 0;
  for (const std::string& name : shading.cacheSeedFiles()) {
    std::error_code ec;
    const bool missing = !std::filesystem::exists(name, ec);
    if (missing && shading.cacheSaveFiles().contains(name)) continue;
    shading::IrradianceFileRecords records;
    if (auto error = shading::readIrradianceFile(name, records)) {
      // A missing seed is a frame before its first: warned. A file there but unreadable is
      // the user's broken file, an error like a broken texture.
      fail(sink, missing ? rib::ErrorCode::NoFile : rib::ErrorCode::BadFile, missing ? rib::Severity::Warning : rib::Severity::Error,
           *error + "; the cache is computed without it");
      continue;
    }
    shading.irradianceCache().add(records.irradiance);
    shading.occlusionCache().add(records.occlusion);
    seeded += records.irradiance.size() + records.occlusion.size();
  }
  return seeded;
}

}  // namespace

PrepassStats fillIrradianceCaches(RenderScene& scene, const Camera& camera, int frameNumber, int xResolution, int yResolution,
                                  const rib::DiagnosticSink& sink) {
  PrepassStats stats;
  shading::FrameShading& shading = scene.shading();
  if (!shading.gathersFromCache()) return stats;
  stats.seeded = seed(shading, sink);
  for (int spacing = kCoarsestSpacing; spacing >= kFinestSpacing; spacing /= 2) {
    const int columns = (xResolution + spacing - 1) / spacing, rows = (yResolution + spacing - 1) / spacing;
    std::vector<shading::GatherRecords> records(size_t(columns) * size_t(rows));
    tbb::parallel_for(0, rows, [&](int row) {
      TraceCounters counters;
      CameraRayTracer tracer(scene, counters);
      std::vector<CameraRay> rays(static_cast<size_t>(columns));
      std::vector<RaySample> seen(static_cast<size_t>(columns));
      const int y = row * spacing + spacing / 2;
      for (int column = 0; column < columns; ++column) {
        const int x = column * spacing + spacing / 2;
        CameraRay& r = rays[size_t(column)];
        r.ray = camera.generate(float(x) + 0.5f, float(y) + 0.5f, 0, 0, 0);
        r.key = {frameNumber, x, y, kPrepassSample + uint32_t(spacing)};
        r.records = &records[size_t(row) * size_t(columns) + size_t(column)];
      }
      tracer.trace(rays, seen);
    });
    stats.rays += records.size();
    for (const shading::GatherRecords& r : records) {
      shading.irradianceCache().add(r.irradiance);
      shading.occlusionCache().add(r.occlusion);
      stats.records += r.irradiance.size() + r.occlusion.size();
    }
  }
  for (const std::string& name : shading.cacheSaveFiles())
    if (auto error = shading::writeIrradianceFile(name, shading.irradianceCache(), shading.occlusionCache()))
      fail(sink, rib::ErrorCode::System, rib::Severity::Error, *error);
  return stats;
}

}  // namespace ribfarm::render
