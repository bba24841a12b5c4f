// light distantlight(intensity, lightcolor, from, to): solar(to - from, 0), parallel light.
#include "ShaderInstance.h"
#include "Shaders.h"

namespace ribfarm::shading {
namespace {

struct Params {
  float intensity = 1;
  Vec3f lightcolor{1, 1, 1};
  Vec3f from{0, 0, 0}, to{0, 0, 1};
};
const ParamSpec<Params> kParams[] = {{"intensity", ParamType::Float, &Params::intensity},
                                     {"lightcolor", ParamType::Color, &Params::lightcolor},
                                     {"from", ParamType::Point, &Params::from},
                                     {"to", ParamType::Point, &Params::to}};

class DistantLight final : public ShaderInstance<LightShader, Params> {
 public:
  DistantLight(const ShaderSource& source, const rib::DiagnosticSink& sink)
      : ShaderInstance(kParams, source, sink), direction_(render::normalize(params().to - params().from)) {}
  Emission illuminate(ShadingGlobals& g, ShadingContext&) const override {
    g.L = direction_;
    g.Cl = params().intensity * params().lightcolor;
    return Emission::Solar;
  }
  bool sameAtEveryPoint() const override { return true; }

 private:
  Vec3f direction_;
};

}  // namespace

std::unique_ptr<Shader> makeDistantLight(const ShaderSource& source, const rib::DiagnosticSink& sink) {
  return std::make_unique<DistantLight>(source, sink);
}

}  // namespace ribfarm::shading
