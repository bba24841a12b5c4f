// light pointlight(intensity, lightcolor, from): illuminate(from), falling off as 1/d^2.
#include "tests/support/reference/ShaderInstance.h"
#include "tests/support/reference/Shaders.h"

namespace ribfarm::shading {
namespace {

struct Params {
  float intensity = 1;
  Vec3f lightcolor{1, 1, 1};
  Vec3f from{0, 0, 0};
};
const ParamSpec<Params> kParams[] = {{"intensity", ParamType::Float, &Params::intensity},
                                     {"lightcolor", ParamType::Color, &Params::lightcolor},
                                     {"from", ParamType::Point, &Params::from, true}};

class PointLight final : public ShaderInstance<LightShader, Params> {
 public:
  using ShaderInstance::ShaderInstance;
  Emission illuminate(ShadingGlobals& g, ShadingContext&) const override {
    g.L = g.Ps - params().from;
    float d2 = dot(g.L, g.L);
    if (!(d2 > 0)) return Emission::None;
    g.Cl = params().intensity * params().lightcolor / d2;
    return Emission::FromPoint;
  }
};

}  // namespace

std::unique_ptr<Shader> makePointLight(const ShaderSource& source, const rib::DiagnosticSink& sink) {
  return std::make_unique<PointLight>(kParams, source, sink);
}

}  // namespace ribfarm::shading
