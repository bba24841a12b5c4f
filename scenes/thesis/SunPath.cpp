#include "scenes/thesis/SunPath.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ribfarm::thesis {
namespace {

// The line the sun moves on, in units of its height above the site: from x = +kReach to
// -kReach at y = -kSouth. kReach 8 puts sunrise and sunset 7 degrees above the horizon (low
// enough for long, warm shadows, high enough that the city is still lit); kSouth 0.2 keeps
// the noon sun 11 degrees south of the zenith (a tropical winter), lighting the fronts the
// camera sees.
constexpr float kReach = 8, kSouth = 0.2f;

float mix(float a, float b, float t) { return a + (b - a) * t; }

}  // namespace

SunState sunAt(float t) {
  SunState s{};
  Vec3 p{kReach * (1 - 2 * t), -kSouth, 1};
  float length = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
  s.towardSun = p * (1 / length);
  s.sol = Vec3{0, 0, 0} - s.towardSun;
  s.elevation = float(std::asin(s.towardSun.z) * 180 / std::numbers::pi);
  // Warm below about 30 degrees, fading smoothly (smoothstep) to white above.
  float high = std::clamp((s.elevation - 5) / 25, 0.f, 1.f);
  s.warmth = 1 - high * high * (3 - 2 * high);
  const float noonLight[3] = {1.0f, 0.98f, 0.94f}, lowLight[3] = {1.0f, 0.62f, 0.32f};
  const float noonDome[3] = {0.2f, 0.2f, 0.2f}, lowDome[3] = {0.32f, 0.2f, 0.1f};
  for (int c = 0; c < 3; ++c) {
    s.lightColor[c] = mix(noonLight[c], lowLight[c], s.warmth);
    s.domeColor[c] = mix(noonDome[c], lowDome[c], s.warmth);
  }
  return s;
}

}  // namespace ribfarm::thesis
