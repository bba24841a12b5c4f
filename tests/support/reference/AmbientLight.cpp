// light ambientlight(intensity, lightcolor): light without a direction, counted by ambient().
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

class AmbientLight final : public ShaderInstance<LightShader, Params> {
 public:
  using ShaderInstance::ShaderInstance;
  Emission illuminate(ShadingGlobals& g, ShadingContext&) const override {
    g.Cl = params().intensity * params().lightcolor;
    return Emission::Ambient;
  }
  bool sameAtEveryPoint() const override { return true; }
};

}  // namespace

std::unique_ptr<Shader> makeAmbientLight(const ShaderSource& source, const rib::DiagnosticSink& sink) {
  return std::make_unique<AmbientLight>(kParams, source, sink);
}

}  // namespace ribfarm::shading
