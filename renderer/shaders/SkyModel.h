#pragma once
// What the two thesis sky shaders (cielo, cielo_trapecio) share: their parameters' meaning,
// the ray in shader space, the light the listings collect, and the choice of optical-depth
// model by the parameter "model".
//
// model "thesis" (the default) is the listing's own method, quirks included, so that the
// thesis RIB renders as it did; the others integrate the same density exactly or to a
// tolerance: "exact" (the closed form without cancellation), "quadrature" (error-controlled,
// parameter "tolerance"), "gauss" (Gauss-Legendre) and "radial" (sigma(r) = A exp(-B r) with r
// the distance from the shader-space origin: the planet-scale model).
#include <optional>
#include <string>

#include "Diagnostics.h"
#include "ShaderParameters.h"
#include "ShadingContext.h"

namespace ribfarm::shading {

enum class SkyModel { Thesis, Exact, Quadrature, Gauss, Radial };

// The model named by the shader's "model" parameter; nullopt (after a warning naming the
// shader, the value and the RIB line) for an unknown name or one not available.
std::optional<SkyModel> skyModelNamed(const std::string& name, const ShaderSource& source,
                                      const rib::DiagnosticSink& sink);

// The listings' light: with iluminacion > 0 every non-ambient light's Cl at the shader-space
// origin (they pass an uninitialised point, zero in BMRT, through transform("shader",
// "current", ...)); otherwise colorilum.
Vec3f skyLight(ShadingContext& ctx, float iluminacion, Vec3f colorilum, const state::Matrix4& shaderToWorld);

}  // namespace ribfarm::shading
