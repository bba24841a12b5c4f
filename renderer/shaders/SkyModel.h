#pragma once
// What the two thesis sky shaders (cielo, cielo_trapecio) share: the light the listings
// collect, the check of their density parameters, and the optical-depth models the parameter
// "model" selects for cielo.
//
// model "thesis" (the default) is the listing's own formula, quirks included, so that the
// thesis RIB renders as it did. The others integrate sigma = A exp(-B z) over the same segment
// correctly, with the methods of ribfarm_atmosphere:
//   "exact"       the closed form without cancellation (atmosphere::exactTau);
//   "quadrature"  error-controlled Gauss-Legendre panels, relative error <= "tolerance"
//                 (atmosphere::boundedStepTau);
//   "gauss"       one Gauss-Legendre rule of "gausspoints" nodes (atmosphere::gaussLegendreTau);
//   "radial"      the global model sigma(r) = A exp(-B (r - R)), r the distance from a planet
//                 centre "planetradius" R below the shader-space origin, by the Chapman-type
//                 evaluation (atmosphere::radialChapmanTau).
#include <optional>
#include <string>

#include "Diagnostics.h"
#include "BoundParameters.h"
#include "ShadingContext.h"

namespace ribfarm::shading {

enum class SkyModel { Thesis, Exact, Quadrature, Gauss, Radial };

struct SkyModelSettings {
  SkyModel model = SkyModel::Thesis;
  float tolerance = 1e-4f;  // quadrature
  int gaussPoints = 16;     // gauss, 1..64
  float planetRadius = 100; // radial
};

// The model named by the shader's "model" parameter, or Thesis after a warning naming the
// shader, the value and the RIB line.
SkyModel skyModelNamed(const std::string& name, const ShaderSource& source, const rib::DiagnosticSink& sink);

// The optical depth from `origin` (shader space) along unit `dir` over length te.
float skyTau(const SkyModelSettings& s, float densidad, float decremento, Vec3f origin, Vec3f dir, float te);

// Whether densidad and decremento make a density (finite, densidad >= 0); reports an error at
// the shader's RIB line otherwise (the shader then leaves Ci and Oi alone).
bool checkSkyParameters(const ShaderSource& source, float densidad, float decremento, const rib::DiagnosticSink& sink);

// The listings' light: with iluminacion > 0 every non-ambient light's Cl at the shader-space
// origin (they pass an uninitialised point, zero in BMRT, through transform("shader",
// "current", ...)); otherwise colorilum.
Vec3f skyLight(ShadingContext& ctx, float iluminacion, Vec3f colorilum, const state::Matrix4& shaderToWorld);

}  // namespace ribfarm::shading
