#include "SkyModel.h"

#include <algorithm>

#include "BoundedStepQuadrature.h"
#include "GaussLegendre.h"
#include "Illuminance.h"
#include "OpticalDepth.h"
#include "RadialAtmosphere.h"
#include "ShaderParameters.h"  // ribfarm_atmosphere's checks

namespace ribfarm::shading {

SkyModel skyModelNamed(const std::string& name, const ShaderSource& source, const rib::DiagnosticSink& sink) {
  if (name == "thesis") return SkyModel::Thesis;
  if (name == "exact") return SkyModel::Exact;
  if (name == "quadrature") return SkyModel::Quadrature;
  if (name == "gauss") return SkyModel::Gauss;
  if (name == "radial") return SkyModel::Radial;
  rib::report(sink, source.where, source.request, rib::ErrorCode::BadToken, rib::Severity::Warning,
              "shader \"" + source.name + "\": unknown model \"" + name +
                  "\" (thesis, exact, quadrature, gauss, radial); the thesis listing is used");
  return SkyModel::Thesis;
}

float skyTau(const SkyModelSettings& s, float densidad, float decremento, Vec3f origin, Vec3f dir, float te) {
  atmosphere::ExponentialDensity<float> air{densidad, decremento};
  atmosphere::AltitudeRay<float> ray{origin.z, dir.z, te};
  switch (s.model) {
    case SkyModel::Thesis:
      return atmosphere::thesisAnalyticTau(air, {origin.z, dir.z, float(atmosphere::kCieloRayLength)});
    case SkyModel::Exact: return atmosphere::exactTau(air, ray);
    case SkyModel::Quadrature: return atmosphere::boundedStepTau(air, ray, s.tolerance).value;
    case SkyModel::Gauss: return atmosphere::gaussLegendreTau(air, ray, s.gaussPoints);
    case SkyModel::Radial: {
      atmosphere::RadialDensity<float> radial{densidad, decremento, s.planetRadius};
      atmosphere::RadialRay<float> r{{origin.x, origin.y, origin.z + s.planetRadius}, {dir.x, dir.y, dir.z}, te};
      return atmosphere::radialChapmanTau(radial, r);
    }
  }
  return 0;
}

bool checkSkyParameters(const ShaderSource& source, float densidad, float decremento, const rib::DiagnosticSink& sink) {
  auto why = atmosphere::checkSkyDensity(source.name, densidad, decremento);
  if (!why) return true;
  rib::report(sink, source.where, source.request, rib::ErrorCode::Range, rib::Severity::Error,
              *why + "; the atmosphere is not applied");
  return false;
}

Vec3f skyLight(ShadingContext& ctx, float iluminacion, Vec3f colorilum, const state::Matrix4& shaderToWorld) {
  if (!(iluminacion > 0)) return colorilum;
  Vec3f li;
  illuminance(ctx, render::transformPoint(shaderToWorld, Vec3f{}), [&](const LightSample& s) { li += s.Cl; });
  return li;
}

}  // namespace ribfarm::shading
