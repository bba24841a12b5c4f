#pragma once
// Runs RIB text through a RibReader into a GraphicsState and keeps what came out.
#include <memory>
#include <string>
#include <vector>

#include "renderer/rib/RibReader.h"
#include "renderer/state/GraphicsState.h"

namespace ribfarm::state::testing {

struct StateRun {
  explicit StateRun(GraphicsStateSettings settings = {})
      : state(std::make_unique<GraphicsState>(
            [this](std::shared_ptr<const FrameScene> f) { frames.push_back(std::move(f)); },
            [this](const rib::Diagnostic& d) { diagnostics.push_back(d); }, settings)) {}

  // Reads `rib` as if it were the file `sourceName`, then ends the stream.
  StateRun& read(const std::string& rib, const std::string& sourceName = "test.rib") {
    rib::ReaderOptions options;
    options.sourceName = sourceName;
    rib::RibReader reader(*state, [this](const rib::Diagnostic& d) { diagnostics.push_back(d); }, options);
    state->setStopCallback([&reader] { reader.stop(); });
    reader.feed(rib.data(), rib.size());
    reader.finish();
    readerStopped = reader.stopped();
    state->setStopCallback(nullptr);
    state->finish();
    return *this;
  }

  std::vector<std::string> errors() const {
    std::vector<std::string> out;
    for (const rib::Diagnostic& d : diagnostics)
      if (d.severity >= rib::Severity::Error && d.code != rib::ErrorCode::NoError) out.push_back(d.format());
    return out;
  }
  // The formatted diagnostics with this code.
  std::vector<std::string> withCode(rib::ErrorCode code) const {
    std::vector<std::string> out;
    for (const rib::Diagnostic& d : diagnostics)
      if (d.code == code) out.push_back(d.format());
    return out;
  }
  const FrameScene& frame(size_t i = 0) const { return *frames.at(i); }

  std::vector<std::shared_ptr<const FrameScene>> frames;
  std::vector<rib::Diagnostic> diagnostics;
  std::unique_ptr<GraphicsState> state;
  bool readerStopped = false;
};

}  // namespace ribfarm::state::testing
