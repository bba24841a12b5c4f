#include "MarchLight.h"

#include <algorithm>

#include "Illuminance.h"

namespace ribfarm::shading {

namespace {

bool everyLightSameEverywhere(const ShadingContext& ctx) {
  if (!ctx.object()) return false;
  for (const BoundLight* l : ctx.object()->lights)
    if (!l->shader || l->emitter || !l->shader->sameAtEveryPoint()) return false;
  return true;
}

}  // namespace

MarchLight::MarchLight(ShadingContext& ctx) : ctx_(ctx), reusable_(everyLightSameEverywhere(ctx)) {}

Vec3f MarchLight::evaluate(Vec3f P) {
  Vec3f li;
  float radius = std::numeric_limits<float>::infinity();
  heldSamples_.clear();
  illuminance(ctx_, P, [&](const LightSample& s) {
    li += s.Cl;
    heldSamples_.push_back(s);
    // Whatever its Cl here (a shadowed sample's is 0): a later sample may only reuse it
    // inside a tube certified clear.
    if (reusable_ && s.light->shadows) radius = std::min(radius, ctx_.frame().casters().clearTube(P, s.L).radius);
  });
  held_ = reusable_ && radius > 0;
  heldLi_ = li;
  tube_ = {P, radius};
  return li;
}

}  // namespace ribfarm::shading
