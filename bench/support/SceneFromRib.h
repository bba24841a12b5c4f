#pragma once
// The last frame of a RIB text, as the benchmarks build their scenes: read in memory and run
// through the graphics state, diagnostics to `sink` (printed by default).
#include <memory>
#include <string>

#include "Diagnostics.h"
#include "FrameScene.h"
#include "GraphicsState.h"
#include "RibReader.h"

namespace ribfarm::bench {

inline std::shared_ptr<const state::FrameScene> sceneFromRib(const std::string& text,
                                                             const rib::DiagnosticSink& sink = rib::printDiagnostic) {
  std::shared_ptr<const state::FrameScene> frame;
  state::GraphicsState gs([&](std::shared_ptr<const state::FrameScene> f) { frame = std::move(f); }, sink);
  rib::RibReader reader(gs, sink);
  reader.feed(text.data(), text.size());
  reader.finish();
  gs.finish();
  return frame;
}

}  // namespace ribfarm::bench
