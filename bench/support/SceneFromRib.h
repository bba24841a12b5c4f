#pragma once
// The last frame of a RIB text or file, as the benchmarks build their scenes: run through the
// graphics state, diagnostics to `sink` (printed by default).
#include <memory>
#include <string>

#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/RibReader.h"
#include "renderer/state/FrameScene.h"
#include "renderer/state/GraphicsState.h"

namespace ribfarm::bench {

template <class Read>
std::shared_ptr<const state::FrameScene> lastFrame(const rib::DiagnosticSink& sink, Read read) {
  std::shared_ptr<const state::FrameScene> frame;
  state::GraphicsState gs([&](std::shared_ptr<const state::FrameScene> f) { frame = std::move(f); }, sink);
  rib::RibReader reader(gs, sink);
  read(reader);
  gs.finish();
  return frame;
}

inline std::shared_ptr<const state::FrameScene> sceneFromRib(const std::string& text,
                                                             const rib::DiagnosticSink& sink = rib::printDiagnostic) {
  return lastFrame(sink, [&](rib::RibReader& reader) {
    reader.feed(text.data(), text.size());
    reader.finish();
  });
}

// Archives and shaders named relative to the file are found beside it.
inline std::shared_ptr<const state::FrameScene> sceneFromRibFile(const std::string& path,
                                                                 const rib::DiagnosticSink& sink = rib::printDiagnostic) {
  return lastFrame(sink, [&](rib::RibReader& reader) { reader.readFile(path); });
}

}  // namespace ribfarm::bench
