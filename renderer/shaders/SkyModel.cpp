#include "SkyModel.h"

#include "Illuminance.h"

namespace ribfarm::shading {

std::optional<SkyModel> skyModelNamed(const std::string& name, const ShaderSource& source,
                                      const rib::DiagnosticSink& sink) {
  if (name == "thesis") return SkyModel::Thesis;
  if (name == "exact") return SkyModel::Exact;
  rib::report(sink, source.where, source.request, rib::ErrorCode::BadToken, rib::Severity::Warning,
              "shader \"" + source.name + "\": unknown model \"" + name +
                  "\" (thesis, exact); the thesis listing is used");
  return std::nullopt;
}

Vec3f skyLight(ShadingContext& ctx, float iluminacion, Vec3f colorilum, const state::Matrix4& shaderToWorld) {
  if (!(iluminacion > 0)) return colorilum;
  Vec3f li;
  illuminance(ctx, render::transformPoint(shaderToWorld, Vec3f{}), [&](const LightSample& s) { li += s.Cl; });
  return li;
}

}  // namespace ribfarm::shading
