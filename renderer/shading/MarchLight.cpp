#include "renderer/shading/MarchLight.h"

#include <algorithm>

#include "renderer/shading/Illuminance.h"

namespace ribfarm::shading {

bool lightsSameEverywhere(const ObjectShading* object) {
  if (!object) return false;
  for (const BoundLight* l : object->lights)
    if (!l->shader || l->emitter || !l->shader->sameAtEveryPoint()) return false;
  return true;
}

CasterBound::ClearTube reuseTube(const FrameShading& frame, Vec3f P, std::span<const LightSample> samples) {
  float radius = std::numeric_limits<float>::infinity();
  for (const LightSample& s : samples) {
    if (s.spread > 0) return {P, 0};
    // Whatever its Cl here (a shadowed sample's is 0): another point may only reuse it inside
    // a tube certified clear.
    if (!s.ambient && s.light->shadows) radius = std::min(radius, frame.casters().clearTube(P, s.L).radius);
  }
  return {P, radius};
}

MarchLight::MarchLight(ShadingContext& ctx) : ctx_(ctx), reusable_(lightsSameEverywhere(ctx.object())) {}

Vec3f MarchLight::evaluate(Vec3f P) {
  Vec3f li;
  heldSamples_.clear();
  illuminance(ctx_, P, [&](const LightSample& s) {
    li += s.Cl;
    heldSamples_.push_back(s);
  });
  tube_ = reusable_ ? reuseTube(ctx_.frame(), P, heldSamples_) : CasterBound::ClearTube{P, 0};
  held_ = reusable_ && tube_.radius > 0;
  heldLi_ = li;
  return li;
}

}  // namespace ribfarm::shading
