#pragma once
// The light a volume march collects at its samples (illuminance(P) { li += Cl; } at every
// sample of a ray), evaluated once and reused along the ray wherever that provably gives the
// same bits: every light of the object is the same at every point (LightShader::sameAtEveryPoint)
// and, for those with shadows, the sample's shadow ray lies in a tube the casters' grid
// certifies clear (CasterBound::clearTube). Elsewhere each sample evaluates its lights.
//
// Usage (one per shader call, the march's sample points in world space):
//   MarchLight light(ctx);
//   Vec3f li = light.at(P);
//   light.each(P, [&](const LightSample& s) { ... s.Cl, s.L ... });  // per light
#include <limits>
#include <span>
#include <vector>

#include "renderer/shading/CasterBound.h"
#include "renderer/shading/ShadingContext.h"

namespace ribfarm::shading {

// Whether every light of `object` is the same at every point (LightShader::sameAtEveryPoint,
// no area lights): the lights evaluated at one point then serve another where reuseTube says.
bool lightsSameEverywhere(const ObjectShading* object);

// Around P, where the lights evaluated there (`samples`, of an object whose lights are the same
// everywhere) give the same bits: the smallest of the shadowing lights' tubes certified clear,
// infinite without shadowing lights; empty (radius 0) where one may be blocked or a broad
// solar light waits for its direction.
CasterBound::ClearTube reuseTube(const FrameShading& frame, Vec3f P, std::span<const LightSample> samples);

class MarchLight {
 public:
  explicit MarchLight(ShadingContext& ctx);

  // Sum of Cl over the non-ambient lights reaching world point P.
  Vec3f at(Vec3f P) { return held_ && tube_.holds(P) ? heldLi_ : evaluate(P); }
  // What illuminance(P) without a cone hands its body, light by light (a march that weighs
  // each light apart, by its own shadow through the volume).
  template <class Body>
  void each(Vec3f P, Body&& body) {
    if (!(held_ && tube_.holds(P))) evaluate(P);
    for (const LightSample& s : heldSamples_) body(s);
  }

 private:
  Vec3f evaluate(Vec3f P);

  ShadingContext& ctx_;
  bool reusable_;  // every light of the object is the same at every point
  bool held_ = false;
  Vec3f heldLi_;
  std::vector<LightSample> heldSamples_;  // of the evaluated point, as illuminance gave them
  // Around the evaluated point: where each shadowing light's ray is certified clear (the
  // smallest of their tubes, all centred there); infinite without shadowing lights.
  CasterBound::ClearTube tube_;
};

}  // namespace ribfarm::shading
