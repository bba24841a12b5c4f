#include "renderer/core/PixelFilter.h"

#include <cmath>
#include <numbers>
#include <string>

namespace ribfarm::core {

std::optional<PixelFilter> PixelFilter::named(std::string_view name, float xwidth, float ywidth) {
  bool separable = name.starts_with("separable-");
  if (separable) name.remove_prefix(10);
  std::optional<FilterKind> kind;
  if (name == "box") kind = FilterKind::Box;
  else if (name == "triangle") kind = FilterKind::Triangle;
  else if (name == "catmull-rom") kind = FilterKind::CatmullRom;
  else if (name == "gaussian") kind = FilterKind::Gaussian;
  else if (name == "sinc") kind = FilterKind::Sinc;
  else if (name == "mitchell") kind = FilterKind::Mitchell;
  else if (name == "blackman-harris") kind = FilterKind::BlackmanHarris;
  else if (name == "disk") kind = FilterKind::Disk;
  if (!kind || !(xwidth > 0) || !(ywidth > 0)) return std::nullopt;
  // Box, triangle, sinc and the windowed kernels are separable by definition in RISpec;
  // catmull-rom, gaussian and disk are radial unless asked otherwise.
  bool radial = *kind == FilterKind::CatmullRom || *kind == FilterKind::Gaussian || *kind == FilterKind::Disk;
  return PixelFilter(*kind, separable || !radial, xwidth, ywidth);
}

float PixelFilter::profile(float t) const {
  float a = std::fabs(t);
  if (a > 1) return 0;
  switch (kind_) {
    case FilterKind::Box: return 1;
    case FilterKind::Triangle: return 1 - a;
    case FilterKind::CatmullRom: {  // RISpec's kernel over its natural support of radius 2
      float r = 2 * a, r2 = r * r;
      return 0.5f * (r < 1 ? 3 * r * r2 - 5 * r2 + 2 : -r * r2 + 5 * r2 - 8 * r + 4);
    }
    case FilterKind::Gaussian: return gaussian(a);
    case FilterKind::Sinc: {  // RISpec's sinc never ends; cut at the width with a 3-lobe Lanczos window
      float x = 3 * a;
      if (x == 0) return 1;
      float px = std::numbers::pi_v<float> * x;
      return std::sin(px) / px * (std::sin(px / 3) / (px / 3));
    }
    case FilterKind::Mitchell: {  // B = C = 1/3 over radius 2
      float x = 2 * a, x2 = x * x, x3 = x2 * x;
      constexpr float B = 1.f / 3, C = 1.f / 3;
      if (x < 1) return ((12 - 9 * B - 6 * C) * x3 + (-18 + 12 * B + 6 * C) * x2 + (6 - 2 * B)) / 6;
      return ((-B - 6 * C) * x3 + (6 * B + 30 * C) * x2 + (-12 * B - 48 * C) * x + (8 * B + 24 * C)) / 6;
    }
    case FilterKind::BlackmanHarris: {
      float x = 0.5f * (t + 1);  // [0, 1] across the support
      constexpr float a0 = 0.35875f, a1 = 0.48829f, a2 = 0.14128f, a3 = 0.01168f;
      constexpr float tau = 2 * std::numbers::pi_v<float>;
      return a0 - a1 * std::cos(tau * x) + a2 * std::cos(2 * tau * x) - a3 * std::cos(3 * tau * x);
    }
    case FilterKind::Disk: return 1;
  }
  return 0;
}

}  // namespace ribfarm::core
