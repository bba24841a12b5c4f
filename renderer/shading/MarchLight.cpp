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

Vec3f MarchLight::at(Vec3f P) {
  if (held_ && tube_.holds(P)) return heldLi_;
  Vec3f li;
  float radius = std::numeric_limits<float>::infinity();
  illuminance(ctx_, P, [&](const LightSample& s) {
    li += s.Cl;
    if (reusable_ && s.light->shadows && (s.Cl.x > 0 || s.Cl.y > 0 || s.Cl.z > 0))
      radius = std::min(radius, ctx_.frame().casters().clearTube(P, s.L).radius);
  });
  held_ = reusable_ && radius > 0;
  heldLi_ = li;
  tube_ = {P, radius};
  return li;
}

}  // namespace ribfarm::shading
