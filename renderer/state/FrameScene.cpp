#include "renderer/state/FrameScene.h"

namespace ribfarm::state {

std::string handleText(const Handle& h) {
  if (const auto* n = std::get_if<int32_t>(&h)) return std::to_string(*n);
  return "\"" + std::get<std::string>(h) + "\"";
}

}  // namespace ribfarm::state
