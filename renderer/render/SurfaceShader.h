#pragma once
// Surface shaders: constant, matte, plastic and RenderMan's defaultsurface, each bound once
// per attribute state with its parameters. Step 3 replaces the fixed set with the shading
// system; the interface stays: shading globals in, Ci and Oi out, lights through a loop.
#include <memory>
#include <span>

#include "Attributes.h"
#include "LightShader.h"
#include "Vector.h"

namespace ribfarm::render {

// The shading globals a surface shader reads (all in world space, which is "current").
struct ShadingGlobals {
  Vec3f P, N, Ng;  // N and Ng oriented (Orientation, Sides), unit length
  Vec3f I;         // from the eye to P, unit length
  Vec3f Cs, Os;
  float u = 0, v = 0, s = 0, t = 0;
  // What each light illuminating this surface sends to P, evaluated once per shading point
  // with shadows already applied.
  std::span<const LightSample> lights;
};

class SurfaceShader {
 public:
  virtual ~SurfaceShader() = default;
  virtual void shade(const ShadingGlobals& g, Vec3f& Ci, Vec3f& Oi) const = 0;
};

// The shader bound by `binding` (defaultsurface when none is); nullptr for an unknown name
// (the caller warns and uses defaultsurface).
std::unique_ptr<SurfaceShader> makeSurfaceShader(const state::ShaderBinding& binding);

}  // namespace ribfarm::render
