// light luzdia(intensity, lightcolor, sol): the thesis sun (Annex 3 of Miranda 2001),
// solar(transform("world", sol), PI) with Cl = intensity * lightcolor.
// As in the listing, `sol` is declared a point, so it goes through the light's full transform
// (a translation in effect at the LightSource shifts the direction) and its default (0,0,-1)
// is a sun straight overhead shining down. The cone of PI is not passed on as a broad solar
// light (Emission::angle): BMRT's illuminance loops saw L along the axis (light travels along
// sol), which is the thesis look (a sun whose direction shades and shadows the city); PRMan's
// broad-light rule would light every surface head on from a cone of PI.
#include "tests/support/reference/ShaderInstance.h"
#include "tests/support/reference/Shaders.h"

namespace ribfarm::shading {
namespace {

struct Params {
  float intensity = 1;
  Vec3f lightcolor{1, 1, 1};
  Vec3f sol{0, 0, -1};
};
const ParamSpec<Params> kParams[] = {{"intensity", ParamType::Float, &Params::intensity},
                                     {"lightcolor", ParamType::Color, &Params::lightcolor},
                                     {"sol", ParamType::Point, &Params::sol}};

class LuzDia final : public ShaderInstance<LightShader, Params> {
 public:
  using ShaderInstance::ShaderInstance;
  Emission illuminate(ShadingGlobals& g, ShadingContext&) const override {
    g.L = params().sol;
    g.Cl = params().intensity * params().lightcolor;
    return Emission::Solar;
  }
  bool sameAtEveryPoint() const override { return true; }
};

}  // namespace

std::unique_ptr<Shader> makeLuzDia(const ShaderSource& source, const rib::DiagnosticSink& sink) {
  return std::make_unique<LuzDia>(kParams, source, sink);
}

}  // namespace ribfarm::shading
