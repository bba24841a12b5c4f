#pragma once
// The highest world-space z any shadow-casting primitive of a frame reaches, from each
// primitive's object-space bound (its control points, or a quadric's extent) through its
// transforms. +infinity when some caster's extent is not known.
#include "FrameScene.h"

namespace ribfarm::shading {

float shadowCasterTop(const state::FrameScene& frame);

}  // namespace ribfarm::shading
