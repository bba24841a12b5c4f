// imager background(bgcolor): the colour behind everything, where the pixel is not covered.
// "color" and "background" are accepted for it too (exporters write either).
#include "tests/support/reference/ShaderInstance.h"
#include "tests/support/reference/Shaders.h"

namespace ribfarm::shading {
namespace {

struct Params {
  Vec3f bgcolor{0, 0, 0};
};
const ParamSpec<Params> kParams[] = {{"bgcolor", ParamType::Color, &Params::bgcolor},
                                     {"color", ParamType::Color, &Params::bgcolor},
                                     {"background", ParamType::Color, &Params::bgcolor}};

class Background final : public ShaderInstance<ImagerShader, Params> {
 public:
  using ShaderInstance::ShaderInstance;
  void shade(ShadingGlobals& g, ShadingContext&) const override { g.Ci += (1 - g.alpha) * params().bgcolor; }
};

}  // namespace

std::unique_ptr<Shader> makeBackground(const ShaderSource& source, const rib::DiagnosticSink& sink) {
  return std::make_unique<Background>(kParams, source, sink);
}

}  // namespace ribfarm::shading
