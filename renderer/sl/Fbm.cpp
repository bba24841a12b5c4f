#include "renderer/sl/Fbm.h"

#include <cmath>

#include "renderer/sl/Builtins.h"
#include "renderer/sl/Noise.h"

namespace ribfarm::sl {
namespace {

float fadeAt(float width, const FbmSettings& s) { return 1 - smoothstep(s.fadeStart, s.fadeEnd, width); }

template <class Shape>
float octaveSum(Vec3f p, Vec3f offset, float filterWidth, const FbmSettings& s, Shape shape) {
  float amplitude = 1, width = filterWidth, sum = 0;
  for (int i = 0; i < s.octaves; ++i) {
    float fade = fadeAt(width, s);
    if (fade <= 0) break;  // every later octave is finer still
    sum += amplitude * fade * shape(signedNoise(p + offset));
    amplitude *= s.gain;
    p *= s.lacunarity;
    width *= s.lacunarity;
  }
  return sum;
}

}  // namespace

bool octavesFadedOut(float filterWidth, const FbmSettings& s) { return s.octaves <= 0 || fadeAt(filterWidth, s) <= 0; }

float fbm(Vec3f p, Vec3f offset, float filterWidth, const FbmSettings& settings) {
  return octaveSum(p, offset, filterWidth, settings, [](float n) { return n; });
}

float turbulence(Vec3f p, Vec3f offset, float filterWidth, const FbmSettings& settings) {
  return octaveSum(p, offset, filterWidth, settings, [](float n) { return std::fabs(n); });
}

}  // namespace ribfarm::sl
