#include "renderer/atmosphere/ShaderParameters.h"

#include <cmath>

namespace ribfarm::atmosphere {
namespace {

std::string prefix(std::string_view shader, std::string_view parameter) {
  std::string text = "shader \"";
  text += shader;
  text += "\": parameter \"";
  text += parameter;
  text += "\" ";
  return text;
}

}  // namespace

std::optional<std::string> checkFiniteParameter(std::string_view shader, std::string_view parameter,
                                                std::span<const float> values) {
  for (size_t i = 0; i < values.size(); ++i) {
    float v = values[i];
    if (std::isfinite(v)) continue;
    std::string text = prefix(shader, parameter);
    text += std::isnan(v) ? "is NaN" : v > 0 ? "is +Inf" : "is -Inf";
    if (values.size() > 1) {
      text += " (value ";
      text += std::to_string(i + 1);
      text += " of ";
      text += std::to_string(values.size());
      text += ")";
    }
    text += "; shader parameters must be finite";
    return text;
  }
  return std::nullopt;
}

std::optional<std::string> checkSkyDensity(std::string_view shader, float densidad, float decremento) {
  if (auto why = checkFiniteParameter(shader, "densidad", {&densidad, 1})) return why;
  if (auto why = checkFiniteParameter(shader, "decremento", {&decremento, 1})) return why;
  if (densidad < 0) {
    std::string text = prefix(shader, "densidad");
    text += "is negative (";
    text += std::to_string(densidad);
    text += "); a density must be >= 0";
    return text;
  }
  return std::nullopt;
}

}  // namespace ribfarm::atmosphere
