#pragma once
// Checks of sky shader parameters at bind time, so NaN or Inf never reaches an integral.
//
// Usage from the shading system when it binds a shader instance from a RIB parameter list:
//   if (auto why = checkFiniteParameter("cielo", "densidad", values))
//     report(file, line, "Atmosphere", *why);          // and do not bind the instance
//   if (auto why = checkSkyDensity("cielo", densidad, decremento)) report(...);
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace ribfarm::atmosphere {

// "shader "cielo": parameter "densidad" is NaN (value 2 of 3); shader parameters must be finite".
std::optional<std::string> checkFiniteParameter(std::string_view shader, std::string_view parameter,
                                                std::span<const float> values);

// densidad must be finite and >= 0 (a negative density makes a negative optical depth);
// decremento must be finite (any sign: < 0 is density growing with altitude).
std::optional<std::string> checkSkyDensity(std::string_view shader, float densidad, float decremento);

}  // namespace ribfarm::atmosphere
