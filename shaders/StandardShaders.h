#pragma once
// The project's shaders (shaders/*.sl and shaders/thesis/*.sl), compiled by ribslc when the
// project is built and built into the renderer. The shading language's finder falls back on
// them when the search path has no shader of the name, as the standard shaders are always
// found in every RenderMan renderer; so every worker of one build runs the same ones.
#include <span>
#include <string_view>

namespace ribfarm::shaders {

struct StandardShader {
  std::string_view name;      // "plastic"
  std::string_view source;    // where it came from, for messages: "shaders/plastic.sl"
  std::string_view compiled;  // the .rso ribslc wrote
};

std::span<const StandardShader> standardShaders();

// nullptr when the project has no shader of that name.
const StandardShader* findStandardShader(std::string_view name);

}  // namespace ribfarm::shaders
