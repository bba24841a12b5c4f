#pragma once
// The sun from sunrise to sunset. Its position moves on a straight line high above the
// site, from east (+x) to west (-x), so its direction sweeps a great circle across the sky
// like the real sun's: low at both ends, highest at noon. Colours follow its elevation: the
// light whiter at noon, redder and yellower at dawn and dusk; the sky dome's 0.2 grey pushed
// toward reds and yellows likewise.
#include "scenes/thesis/MeshBuilder.h"

namespace ribfarm::thesis {

struct SunState {
  Vec3 towardSun;      // unit vector from the ground toward the sun
  Vec3 sol;            // luzdia's "sol": the direction the light travels (-towardSun)
  float elevation;     // degrees above the horizon
  float warmth;        // 1 at the horizon, 0 high in the sky
  float lightColor[3];
  float domeColor[3];
};

// t in [0, 1]: 0 sunrise, 0.5 noon, 1 sunset.
SunState sunAt(float t);

}  // namespace ribfarm::thesis
