#include "renderer/shading/CoordinateSystems.h"

namespace ribfarm::shading {

CoordinateSystems::CoordinateSystems(const state::FrameScene& frame) {
  for (const auto& [name, samples] : frame.coordinateSystems) {
    const state::Matrix4& toWorld = samples.first();
    // A singular named space (a Scale 0 before CoordinateSystem) cannot be inverted: points
    // transformed into it are left where they are rather than made NaN.
    named_[name] = {toWorld, toWorld.inverse().value_or(state::Matrix4())};
  }
  named_["world"] = {};
  named_["current"] = {};
}

std::optional<Space> CoordinateSystems::find(std::string_view name, const Space& object, const Space& shader) const {
  if (name == "object") return object;
  if (name == "shader") return shader;
  if (auto it = named_.find(name); it != named_.end()) return it->second;
  return std::nullopt;
}

}  // namespace ribfarm::shading
