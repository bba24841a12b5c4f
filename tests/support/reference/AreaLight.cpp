// light arealight(intensity, lightcolor): called at sample points P (normal N) on the light's
// surface, illuminate(P, N, PI/2) with 1/d^2 and the cosine at the emitter; the renderer
// weights each of a light's samples by its area over the sample count, so the sum estimates
// the light the whole surface sends.
#include <cmath>

#include "tests/support/reference/ShaderInstance.h"
#include "tests/support/reference/Shaders.h"

namespace ribfarm::shading {
namespace {

struct Params {
  float intensity = 1;
  Vec3f lightcolor{1, 1, 1};
};
const ParamSpec<Params> kParams[] = {{"intensity", ParamType::Float, &Params::intensity},
                                     {"lightcolor", ParamType::Color, &Params::lightcolor}};

class AreaLight final : public ShaderInstance<LightShader, Params> {
 public:
  using ShaderInstance::ShaderInstance;
  Emission illuminate(ShadingGlobals& g, ShadingContext&) const override {
    g.L = g.Ps - g.P;
    float d2 = dot(g.L, g.L);
    float cosine = dot(g.N, g.L);
    if (!(d2 > 0) || cosine <= 0) return Emission::None;
    g.Cl = params().intensity * params().lightcolor * (cosine / (d2 * std::sqrt(d2)));
    return Emission::FromPoint;
  }
};

}  // namespace

std::unique_ptr<Shader> makeAreaLight(const ShaderSource& source, const rib::DiagnosticSink& sink) {
  return std::make_unique<AreaLight>(kParams, source, sink);
}

}  // namespace ribfarm::shading
