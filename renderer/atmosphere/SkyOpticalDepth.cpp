#include "renderer/atmosphere/SkyOpticalDepth.h"

#include <algorithm>
#include <cmath>

#include "renderer/atmosphere/BoundedStepQuadrature.h"
#include "renderer/atmosphere/GaussLegendre.h"
#include "renderer/atmosphere/OpticalDepth.h"
#include "renderer/atmosphere/RadialAtmosphere.h"

namespace ribfarm::atmosphere {

std::optional<SkyModel> skyModelNamed(std::string_view name) {
  if (name == "thesis") return SkyModel::Thesis;
  if (name == "exact") return SkyModel::Exact;
  if (name == "quadrature") return SkyModel::Quadrature;
  if (name == "gauss") return SkyModel::Gauss;
  if (name == "radial") return SkyModel::Radial;
  return std::nullopt;
}

SkyModelSettings SkyModelSettings::of(SkyModel model, float tolerance, float gaussPoints, float planetRadius) {
  SkyModelSettings s;
  s.model = model;
  s.tolerance = std::isfinite(tolerance) ? std::clamp(tolerance, 1e-6f, 0.5f) : s.tolerance;
  s.gaussPoints = std::isfinite(gaussPoints) ? int(std::clamp(gaussPoints, 1.f, float(kMaxGaussLegendrePoints))) : s.gaussPoints;
  s.planetRadius = std::isfinite(planetRadius) ? std::max(planetRadius, 0.f) : s.planetRadius;
  return s;
}

float skyTau(const SkyModelSettings& s, float densidad, float decremento, const std::array<float, 3>& origin,
             const std::array<float, 3>& dir, float te) {
  ExponentialDensity<float> air{densidad, decremento};
  AltitudeRay<float> ray{origin[2], dir[2], te};
  switch (s.model) {
    case SkyModel::Thesis: return thesisAnalyticTau(air, {origin[2], dir[2], float(kCieloRayLength)});
    case SkyModel::Exact: return exactTau(air, ray);
    case SkyModel::Quadrature: return boundedStepTau(air, ray, s.tolerance).value;
    case SkyModel::Gauss: return gaussLegendreTau(air, ray, s.gaussPoints);
    case SkyModel::Radial: {
      RadialDensity<float> radial{densidad, decremento, s.planetRadius};
      RadialRay<float> r{{origin[0], origin[1], origin[2] + s.planetRadius}, {dir[0], dir[1], dir[2]}, te};
      return radialChapmanTau(radial, r);
    }
  }
  return 0;
}

}  // namespace ribfarm::atmosphere
