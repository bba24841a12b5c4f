#include "renderer/shading/IrradianceGradients.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ribfarm::shading {
namespace {

// The integral of tan(theta) over sin^2 theta = u (the cosine-weighted measure), so a ring's
// mean tan(theta) is exact for a ring of one value, horizon ring included.
double tanIntegral(double u) { return std::asin(std::sqrt(u)) - std::sqrt(u * (1 - u)); }

}  // namespace

Vec3f HemisphereFrame::along(float theta, float phi) const {
  const float sine = std::sin(theta);
  return t * (sine * std::cos(phi)) + s * (sine * std::sin(phi)) + n * std::cos(theta);
}

HemisphereFrame hemisphereFrame(Vec3f n) {
  // Duff et al.'s branchless construction.
  const float sign = std::copysign(1.f, n.z), a = -1 / (sign + n.z), b = n.x * n.y * a;
  return {{1 + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
}

IrradianceGradients irradianceGradients(const HemisphereFrame& frame, int side, std::span<const CellSample> cells,
                                        float nearest, float radius) {
  IrradianceGradients g;
  if (side < 2 || cells.size() != size_t(side) * size_t(side)) return g;
  const float m = float(side), wedge = 2 * std::numbers::pi_v<float> / m;
  const auto cell = [&](int j, int k) -> const CellSample& { return cells[size_t(j) * size_t(side) + size_t((k + side) % side)]; };
  const auto nearer = [&](const CellSample& a, const CellSample& b) {
    const float d = std::min(a.distance, b.distance);
    return std::max(std::isnan(d) ? nearest : d, nearest);
  };
  Vec3f rotation[3], translation[3];
  for (int k = 0; k < side; ++k) {
    const float phi = wedge * (float(k) + 0.5f), border = wedge * float(k);
    const Vec3f u = frame.along(std::numbers::pi_v<float> / 2, phi), v = frame.along(std::numbers::pi_v<float> / 2, phi + std::numbers::pi_v<float> / 2);
    const Vec3f across = frame.along(std::numbers::pi_v<float> / 2, border + std::numbers::pi_v<float> / 2);  // across the border with wedge k - 1
    for (int j = 0; j < side; ++j) {
      const CellSample& here = cell(j, k);
      const float inner = float(j) / m, outer = float(j + 1) / m;  // sin^2 theta at the ring's borders
      const float meanTan = float(m * (tanIntegral(outer) - tanIntegral(inner)));
      // Across the ring border below (theta-): sin theta cos^2 theta over the nearer distance.
      Vec3f ring, wedgeStep;
      if (j > 0) {
        const CellSample& below = cell(j - 1, k);
        ring = u * (wedge * std::sqrt(inner) * (1 - inner) / nearer(here, below));
      }
      // Across the wedge border at `border`: the ring's extent in sin theta over the nearer distance.
      const CellSample& before = cell(j, k - 1);
      wedgeStep = across * ((std::sqrt(outer) - std::sqrt(inner)) / nearer(here, before));
      for (int c = 0; c < 3; ++c) {
        rotation[c] += v * (here.value[c] * meanTan);
        if (j > 0) translation[c] += ring * (here.value[c] - cell(j - 1, k).value[c]);
        translation[c] += wedgeStep * (here.value[c] - before.value[c]);
      }
    }
  }
  const auto bounded = [](Vec3f v, float most) {
    const float l = core::length(v);
    if (!finite(v) || !std::isfinite(l) || !(most > 0)) return Vec3f{};
    return l > most ? v * (most / l) : v;
  };
  for (int c = 0; c < 3; ++c) {
    float brightest = 0;
    for (const CellSample& s : cells)
      if (std::isfinite(s.value[c])) brightest = std::max(brightest, std::abs(s.value[c]));
    // The cells' values are E / pi: the rotation sum is over side^2 samples of pi L tan, the
    // translation sum Ward and Heckbert's dE over pi.
    g.rotation[size_t(c)] = bounded(rotation[c] / (m * m), brightest);
    g.translation[size_t(c)] = bounded(translation[c] / std::numbers::pi_v<float>, brightest / radius);
  }
  return g;
}

}  // namespace ribfarm::shading
