// ribfarm's own builtins for the thesis sky: numerics that need more care than a shader's
// few lines give them (docs/shading-language.md).
//   float skyopticaldepth(string model; float densidad, decremento; point origin;
//                         vector direction; float te, tolerance, gausspoints, planetradius)
// is the optical depth of sigma = densidad exp(-decremento z) from origin along the unit
// direction over te, by the model named (SkyOpticalDepth.h; an unknown name is "thesis").
#include "renderer/atmosphere/SkyOpticalDepth.h"
#include "renderer/slexec/BuiltinAdapter.h"
#include "renderer/slexec/BuiltinOperations.h"

namespace ribfarm::slexec {
namespace {

void runSkyOpticalDepth(Exec& x, const Instruction& in, Mask m) {
  const atmosphere::SkyModel model = atmosphere::skyModelNamed(x.str(in.args[0])).value_or(atmosphere::SkyModel::Thesis);
  forResult(x, in, m, [&](int lane) {
    const auto s = atmosphere::SkyModelSettings::of(model, x.f(in.args[6], lane), x.f(in.args[7], lane), x.f(in.args[8], lane));
    const Vec3f origin = x.v(in.args[3], lane), direction = x.v(in.args[4], lane);
    x.setF(in.dst, lane,
           atmosphere::skyTau(s, x.f(in.args[1], lane), x.f(in.args[2], lane), {origin.x, origin.y, origin.z},
                              {direction.x, direction.y, direction.z}, x.f(in.args[5], lane)));
  });
}

}  // namespace

std::vector<BuiltinEntry> atmosphereBuiltins() {
  return {{"float skyopticaldepth(string, float, float, point, vector, float, float, float, float)", runSkyOpticalDepth}};
}

}  // namespace ribfarm::slexec
