#pragma once
// The optical depth of the thesis sky by the model a sky shader's "model" parameter names
// (cielo in C++ and in the shading language, through skyopticaldepth()):
//   "thesis"      the listing's own formula, quirks included (thesisAnalyticTau over the
//                 listing's length 3, whatever te is), so that the thesis RIB renders as it did;
//   "exact"       the closed form without cancellation (exactTau);
//   "quadrature"  error-controlled Gauss-Legendre panels, relative error <= tolerance
//                 (boundedStepTau);
//   "gauss"       one Gauss-Legendre rule of gaussPoints nodes (gaussLegendreTau);
//   "radial"      sigma(r) = A exp(-B (r - R)), r the distance from a planet centre
//                 planetRadius R below the shader-space origin (radialChapmanTau).
#include <array>
#include <optional>
#include <string_view>

namespace ribfarm::atmosphere {

enum class SkyModel { Thesis, Exact, Quadrature, Gauss, Radial };

// The model of that name; nullopt for any other.
std::optional<SkyModel> skyModelNamed(std::string_view name);

struct SkyModelSettings {
  SkyModel model = SkyModel::Thesis;
  float tolerance = 1e-4f;  // quadrature
  int gaussPoints = 16;     // gauss, 1..64
  float planetRadius = 100; // radial

  // The settings a shader's parameters ask for, brought into range: tolerances below float's
  // reach and rules outside 1..64 points (or not finite) are clamped, a negative radius is 0.
  static SkyModelSettings of(SkyModel model, float tolerance, float gaussPoints, float planetRadius);
};

// The optical depth from `origin` (shader space, z the altitude) along unit `dir` over length
// te through sigma = densidad exp(-decremento z).
float skyTau(const SkyModelSettings& s, float densidad, float decremento, const std::array<float, 3>& origin,
             const std::array<float, 3>& dir, float te);

}  // namespace ribfarm::atmosphere
