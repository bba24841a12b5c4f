// Ward and Heckbert's gradients on an analytic case: a point on the floor (normal +z) in
// front of a wall x = a of radiance Lw and height h, infinitely wide. In the plane of x and z
// the wall spans the directions from the horizon to atan(a / h) from the normal, so the
// floor's value (E / pi) is Lw (1 - a / sqrt(a^2 + h^2)) / 2; stepping towards the wall
// (a shrinks) and tilting the normal towards it (about +y) change it by what that formula's
// derivatives say.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "renderer/shading/IrradianceGradients.h"

namespace ribfarm::shading {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr float kPi = std::numbers::pi_v<float>;
// Fine enough that the estimate's bias (the nearer distance is a cell centre's, about 1 / side
// of the slope) is within the tolerances; a wrong sign or term is far outside them.
constexpr int kSide = 64;

struct Wall {
  float a = 1, h = 2, radiance = 1;
  // The cells of a gather at the origin about +z, each sampled at its centre.
  std::vector<CellSample> cells(const HemisphereFrame& frame) const {
    std::vector<CellSample> out;
    for (int j = 0; j < kSide; ++j)
      for (int k = 0; k < kSide; ++k) {
        const float theta = std::asin(std::sqrt((float(j) + 0.5f) / kSide)), phi = 2 * kPi * (float(k) + 0.5f) / kSide;
        const Vec3f d = frame.along(theta, phi);
        const float t = d.x > 0 ? a / d.x : kInfinity;
        out.push_back(t * d.z < h ? CellSample{{radiance, radiance, radiance}, t} : CellSample{{}, kInfinity});
      }
    return out;
  }
  float value() const { return radiance * (1 - a / std::hypot(a, h)) / 2; }
  float towardsWall() const { return radiance * h * h / (2 * std::pow(a * a + h * h, 1.5f)); }  // d value / dx
  float tiltTowardsWall() const { return radiance * h / (2 * std::hypot(a, h)); }             // d value / d angle about +y
};

TEST(IrradianceGradients, AWallsTranslationGradientPointsAtItWithTheAnalyticSlope) {
  const HemisphereFrame frame = hemisphereFrame({0, 0, 1});
  for (const Wall wall : {Wall{1, 2, 1}, Wall{0.5f, 1, 3}, Wall{2, 1, 1}}) {
    const std::vector<CellSample> cells = wall.cells(frame);
    float mean = 0;
    for (const CellSample& c : cells) mean += c.value.x / float(cells.size());
    ASSERT_NEAR(mean, wall.value(), 0.02f * wall.radiance);
    const IrradianceGradients g = irradianceGradients(frame, kSide, cells, 1e-3f, 1);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(g.translation[c].x, wall.towardsWall(), 0.08f * wall.towardsWall()) << wall.a << " " << wall.h;
      EXPECT_NEAR(g.translation[c].y, 0, 0.02f * wall.towardsWall());
      EXPECT_NEAR(g.translation[c].z, 0, 1e-6f);  // in the tangent plane
    }
  }
}

TEST(IrradianceGradients, TurningTheNormalTowardsAWallGainsWhatTheFormulaSays) {
  const HemisphereFrame frame = hemisphereFrame({0, 0, 1});
  for (const Wall wall : {Wall{1, 2, 1}, Wall{0.5f, 1, 3}, Wall{2, 1, 1}}) {
    const IrradianceGradients g = irradianceGradients(frame, kSide, wall.cells(frame), 1e-3f, 1);
    // Turning +z about +y by alpha: cross(N, N') = (0, sin alpha, 0).
    EXPECT_NEAR(g.rotation[0].y, wall.tiltTowardsWall(), 0.05f * wall.tiltTowardsWall()) << wall.a << " " << wall.h;
    EXPECT_NEAR(g.rotation[0].x, 0, 0.02f * wall.tiltTowardsWall());
    EXPECT_NEAR(g.rotation[0].z, 0, 1e-5f);
  }
}

TEST(IrradianceGradients, EscapedRaysNearHitsAndBadSamplesGiveFiniteGradients) {
  const HemisphereFrame frame = hemisphereFrame({0, 0, -1});  // the other branch of the frame
  std::vector<CellSample> empty(kSide * kSide, CellSample{{}, kInfinity});
  IrradianceGradients g = irradianceGradients(frame, kSide, empty, 1e-3f, 1);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(g.translation[c], (Vec3f{}));
    EXPECT_EQ(g.rotation[c], (Vec3f{}));
  }
  // Half the cells hit something at the point itself: the nearest distance bounds the slope.
  std::vector<CellSample> touching = empty;
  for (size_t i = 0; i < touching.size(); i += 2) touching[i] = {{1, 1, 1}, 0};
  g = irradianceGradients(frame, kSide, touching, 0.01f, 0.5f);
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(core::length(g.translation[c]), 0);
    EXPECT_LE(core::length(g.translation[c]), 1 / 0.5f * 1.0001f);  // the brightest cell across the radius
    EXPECT_LE(core::length(g.rotation[c]), 1.0001f);
  }
  std::vector<CellSample> bad = touching;
  bad[3] = {{std::numeric_limits<float>::quiet_NaN(), kInfinity, 1}, std::numeric_limits<float>::quiet_NaN()};
  g = irradianceGradients(frame, kSide, bad, 0.01f, 0.5f);
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(g.translation[c][i]) && std::isfinite(g.rotation[c][i]));
  EXPECT_EQ(irradianceGradients(frame, 1, std::vector<CellSample>(1), 0.01f, 1).rotation[0], (Vec3f{}));
  EXPECT_EQ(irradianceGradients(frame, kSide, std::vector<CellSample>(5), 0.01f, 1).rotation[0], (Vec3f{}));
}

// Normals along every axis and near the frame's seam (n.z = -1): the frame stays orthonormal
// and the gradients of cells of any values stay within their bounds.
TEST(IrradianceGradients, GrazingAndSeamNormalsGiveBoundedGradients) {
  for (const Vec3f n : {Vec3f{1, 0, 0}, Vec3f{0, 1, 0}, Vec3f{0, 0, -1}, core::normalize(Vec3f{1e-7f, 0, -1}),
                        core::normalize(Vec3f{1, 1e-6f, 1e-6f})}) {
    const HemisphereFrame f = hemisphereFrame(n);
    EXPECT_NEAR(dot(f.t, f.s), 0, 1e-5f);
    EXPECT_NEAR(dot(f.t, n), 0, 1e-5f);
    EXPECT_NEAR(core::length(core::cross(f.t, f.s) - n), 0, 1e-5f);
    std::vector<CellSample> cells;
    for (int i = 0; i < kSide * kSide; ++i)
      cells.push_back({{float(i % 7) / 6, float(i % 3), 0}, i % 5 == 0 ? kInfinity : 0.001f * float(i % 11)});
    const IrradianceGradients g = irradianceGradients(f, kSide, cells, 0.01f, 0.25f);
    for (int c = 0; c < 3; ++c) {
      const float brightest = c == 0 ? 1 : c == 1 ? 2 : 0;
      EXPECT_LE(core::length(g.translation[c]), brightest / 0.25f * 1.0001f);
      EXPECT_LE(core::length(g.rotation[c]), brightest * 1.0001f);
      EXPECT_NEAR(dot(g.translation[c], n), 0, 1e-3f);  // in the tangent plane
    }
  }
}

}  // namespace
}  // namespace ribfarm::shading
