#include "JobIntake.h"

#include "FrameOutputs.h"
#include "FrameSelection.h"
#include "FrameSplitter.h"
#include "RequestTee.h"
#include "RibReader.h"

namespace ribfarm::server {

namespace {

// Collects Option "ribfarm" parameters as text.
class JobOptionScanner : public rib::RequestHandler {
 public:
  explicit JobOptionScanner(std::map<std::string, std::string>& out) : out_(out) {}
  void request(const rib::Request& r) override {
    if (r.id != rib::RequestId::Option || r.s(0) != "ribfarm") return;
    for (const rib::Parameter& p : r.params) {
      if (const auto* s = p.strings(); s && !s->empty()) out_[p.name] = s->front();
      else if (const auto* i = p.ints(); i && !i->empty()) out_[p.name] = std::to_string(i->front());
      else if (const auto* f = p.floats(); f && !f->empty()) out_[p.name] = std::to_string(int(f->front()));
    }
  }

 private:
  std::map<std::string, std::string>& out_;
};

}  // namespace

Intake readJob(const std::string& rib, const std::string& sourceName, const std::string& frames,
               const farm::TreeReader& tree) {
  Intake intake;
  auto selection = frames.empty() ? render::FrameSelection::all() : render::FrameSelection::parse(frames);
  if (!selection) {
    intake.error = "frames \"" + frames + "\" is not a list of frames like 1-20,25";
    return intake;
  }
  std::string errors;
  auto sink = [&](const rib::Diagnostic& d) {
    intake.log += d.format() + "\n";
    if (d.severity >= rib::Severity::Error) errors += d.format() + "\n";
  };
  farm::ReferenceScanner scanner;
  rib::FrameSplitter splitter([&](rib::FrameChunk&& chunk) {
    if (!selection->contains(chunk.number)) return;
    IntakeFrame frame;
    frame.number = chunk.number;
    frame.files = farm::referencedFiles(chunk.references, scanner.searchPaths(), "", tree);
    frame.outputs = frameOutputs(chunk.rib, sourceName);
    frame.rib = std::move(chunk.rib);
    intake.frames.push_back(std::move(frame));
  });
  JobOptionScanner jobOptions(intake.options);
  rib::RequestTee both({&splitter, &scanner, &jobOptions});
  rib::ReaderOptions options;
  options.sourceName = sourceName;
  rib::RibReader reader(both, sink, options);
  reader.feed(rib.data(), rib.size());
  reader.finish();
  splitter.finish();

  for (const std::string& u : scanner.unsafe()) errors += u + "\n";
  for (const IntakeFrame& f : intake.frames) {
    if (!f.outputs) errors += sourceName + ": frame " + std::to_string(f.number) + " has no world to render\n";
    else if (auto bad = displayOutsideOutput(*f.outputs)) errors += sourceName + ": frame " + std::to_string(f.number) + ": " + *bad + "\n";
  }
  if (errors.empty() && intake.frames.empty()) errors = sourceName + ": no frames to render\n";
  if (!errors.empty()) {
    errors.pop_back();
    intake.error = std::move(errors);
    intake.frames.clear();
  }
  return intake;
}

std::vector<std::array<float, 4>> tileCrops(const std::array<float, 4>& window, int columns, int rows) {
  auto edge = [](float from, float to, int i, int n) {
    if (i == 0) return from;
    if (i == n) return to;
    return from + (to - from) * float(i) / float(n);
  };
  std::vector<std::array<float, 4>> tiles;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      tiles.push_back({edge(window[0], window[1], c, columns), edge(window[0], window[1], c + 1, columns),
                       edge(window[2], window[3], r, rows), edge(window[2], window[3], r + 1, rows)});
  return tiles;
}

}  // namespace ribfarm::server
