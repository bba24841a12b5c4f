#include "server/FrameOutputs.h"

#include "farm/JobPaths.h"
#include "renderer/rib/RibReader.h"
#include "renderer/state/GraphicsState.h"

namespace ribfarm::server {
namespace {

// Passes the requests outside WorldBegin/WorldEnd (and those two) to the graphics state.
// Archives are not read: options come before the world, in the frame's own RIB.
class WorldSkipper : public rib::RequestHandler {
 public:
  explicit WorldSkipper(rib::RequestHandler& next) : next_(next) {}
  void request(const rib::Request& r) override {
    if (r.id == rib::RequestId::WorldBegin && depth_++ == 0) next_.request(r);
    else if (r.id == rib::RequestId::WorldEnd && depth_ > 0 && --depth_ == 0) next_.request(r);
    else if (depth_ == 0 && r.id != rib::RequestId::ReadArchive && r.id != rib::RequestId::Procedural) next_.request(r);
  }

 private:
  rib::RequestHandler& next_;
  int depth_ = 0;
};

}  // namespace

std::shared_ptr<const state::FrameScene> frameOutputs(const std::string& rib, const std::string& sourceName) {
  std::shared_ptr<const state::FrameScene> frame;
  auto quiet = [](const rib::Diagnostic&) {};
  state::GraphicsState graphics([&](std::shared_ptr<const state::FrameScene> f) { if (!frame) frame = std::move(f); },
                                quiet);
  WorldSkipper skipper(graphics);
  rib::ReaderOptions options;
  options.sourceName = sourceName;
  rib::RibReader reader(skipper, quiet, options);
  reader.feed(rib.data(), rib.size());
  reader.finish();
  graphics.finish();
  return frame;
}

std::optional<std::string> displayOutsideOutput(const state::FrameScene& frame, std::string_view rib) {
  for (const state::Display& d : frame.options.displays) {
    std::string name = d.name;
    if (!name.empty() && name[0] == '+') name.erase(0, 1);
    if (!name.empty() && !farm::isSafeRelativePath(name))
      // As the RIB gives it: an added display's '+' is not kept in its name.
      return "Display: \"" + std::string(rib.find("\"+" + d.name + "\"") != std::string_view::npos ? "+" : "") + d.name +
             "\" would be written outside the job's output directory";
  }
  return std::nullopt;
}

std::optional<double> videoFrameRate(const state::FrameScene& frame) {
  for (const char* option : {"ribfarm", "user"}) {
    auto list = frame.options.options.find(option);
    if (list == frame.options.options.end()) continue;
    for (const rib::Parameter& p : list->second) {
      if (p.name != "fps") continue;
      double fps = 0;
      if (const auto* f = p.floats(); f && !f->empty()) fps = f->front();
      else if (const auto* i = p.ints(); i && !i->empty()) fps = i->front();
      if (fps > 0) return fps;
    }
  }
  return std::nullopt;
}

}  // namespace ribfarm::server
