#include "renderer/sl/Spline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace ribfarm::sl {
namespace {

using Matrix = std::array<std::array<float, 4>, 4>;

struct BasisInfo {
  Matrix m;  // coefficients of t^3, t^2, t, 1 (rows) for the four knots of a segment (columns)
  int step;
};

BasisInfo info(SplineBasis basis) {
  switch (basis) {
    case SplineBasis::CatmullRom:
      return {{{{-0.5f, 1.5f, -1.5f, 0.5f}, {1, -2.5f, 2, -0.5f}, {-0.5f, 0, 0.5f, 0}, {0, 1, 0, 0}}}, 1};
    case SplineBasis::BSpline:
      return {{{{-1 / 6.f, 0.5f, -0.5f, 1 / 6.f},
                {0.5f, -1, 0.5f, 0},
                {-0.5f, 0, 0.5f, 0},
                {1 / 6.f, 2 / 3.f, 1 / 6.f, 0}}},
              1};
    case SplineBasis::Bezier:
      return {{{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}}}, 3};
    case SplineBasis::Hermite:
      return {{{{2, 1, -2, 1}, {-3, -2, 3, -1}, {0, 1, 0, 0}, {1, 0, 0, 0}}}, 2};
    case SplineBasis::Linear:
      return {{{{0, 0, 0, 0}, {0, 0, 0, 0}, {0, -1, 1, 0}, {0, 1, 0, 0}}}, 1};
  }
  return {};
}

template <class V>
V evaluate(SplineBasis basis, float value, std::span<const V> knots) {
  if (auto why = splineKnotError(basis, knots.size())) throw std::invalid_argument(*why);
  BasisInfo b = info(basis);
  int segments = int(knots.size() - 4) / b.step + 1;
  float x = std::isnan(value) ? 0.f : std::clamp(value, 0.f, 1.f) * float(segments);
  int segment = std::min(int(x), segments - 1);
  float t = x - float(segment);
  std::array<float, 4> powers = {t * t * t, t * t, t, 1};
  V result{};
  for (size_t j = 0; j < 4; ++j) {
    float w = 0;
    for (size_t i = 0; i < 4; ++i) w += powers[i] * b.m[i][j];
    result = result + knots[size_t(segment * b.step) + j] * w;
  }
  return result;
}

}  // namespace

std::optional<SplineBasis> splineBasisNamed(std::string_view name) {
  if (name == "catmull-rom") return SplineBasis::CatmullRom;
  if (name == "b-spline" || name == "bspline") return SplineBasis::BSpline;
  if (name == "bezier") return SplineBasis::Bezier;
  if (name == "hermite") return SplineBasis::Hermite;
  if (name == "linear") return SplineBasis::Linear;
  return std::nullopt;
}

std::optional<std::string> splineKnotError(SplineBasis basis, size_t count) {
  int step = info(basis).step;
  if (count >= 4 && (count - 4) % size_t(step) == 0) return std::nullopt;
  std::string text = "spline: ";
  text += std::to_string(count);
  text += step == 1 ? " knots; this basis needs at least 4"
                    : step == 2 ? " knots; hermite needs 4, 6, 8, ... (value/tangent pairs)"
                                : " knots; bezier needs 4, 7, 10, ... (3k + 1)";
  return text;
}

float spline(SplineBasis basis, float value, std::span<const float> knots) {
  return evaluate<float>(basis, value, knots);
}
Vec3f spline(SplineBasis basis, float value, std::span<const Vec3f> knots) {
  return evaluate<Vec3f>(basis, value, knots);
}

}  // namespace ribfarm::sl
