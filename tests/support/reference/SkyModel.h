#pragma once
// What the two thesis sky shaders (cielo, cielo_trapecio) share: the light the listings
// collect, the check of their density parameters, and the optical-depth model the parameter
// "model" selects for cielo (SkyOpticalDepth.h).
#include <optional>
#include <string>

#include "renderer/rib/Diagnostics.h"
#include "renderer/shading/BoundParameters.h"
#include "renderer/shading/ShadingContext.h"
#include "renderer/atmosphere/SkyOpticalDepth.h"

namespace ribfarm::shading {

// The model named by the shader's "model" parameter, or Thesis after a warning naming the
// shader, the value and the RIB line.
atmosphere::SkyModel skyModelNamed(const std::string& name, const ShaderSource& source, const rib::DiagnosticSink& sink);

// Whether densidad and decremento make a density (finite, densidad >= 0); reports an error at
// the shader's RIB line otherwise (the shader then leaves Ci and Oi alone).
bool checkSkyParameters(const ShaderSource& source, float densidad, float decremento, const rib::DiagnosticSink& sink);

// The listings' light: with iluminacion > 0 every non-ambient light's Cl at the shader-space
// origin (they pass an uninitialised point, zero in BMRT, through transform("shader",
// "current", ...)); otherwise colorilum.
Vec3f skyLight(ShadingContext& ctx, float iluminacion, Vec3f colorilum, const state::Matrix4& shaderToWorld);

}  // namespace ribfarm::shading
