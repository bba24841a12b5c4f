#pragma once
// Light sources: the standard RenderMan lights (ambientlight, distantlight, pointlight,
// spotlight), each instance bound once per frame with its parameters and its shader space.
// Step 3 replaces the fixed set with the shading system; the interface stays: a light is
// asked what it sends toward a surface point.
#include <memory>
#include <string>

#include "FrameScene.h"
#include "Vector.h"

namespace ribfarm::render {

// What one light sends to a point: RenderMan's L (from the light toward the point) and Cl.
struct LightSample {
  Vec3f L;           // unnormalised; zero for ambient light
  Vec3f Cl;          // colour arriving at the point
  bool ambient = false;
  float distance = 0;  // to the light along -L (infinite for distant lights)
};

class LightShader {
 public:
  virtual ~LightShader() = default;
  virtual LightSample illuminate(Vec3f P) const = 0;
};

// The light for a LightSource; nullptr when its shader is unknown (the caller warns).
std::unique_ptr<LightShader> makeLightShader(const state::Light& light);

}  // namespace ribfarm::render
