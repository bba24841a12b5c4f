#pragma once
// Ward and Heckbert's irradiance gradients ("Irradiance Gradients", 1992): how a hemisphere
// gather's value changes as its normal turns (rotation) and as its point moves in its tangent
// plane (translation), estimated from the same stratified, cosine-weighted samples as the
// value. The hemisphere is cut into side x side cells: `side` rings of equal cosine-weighted
// area (sin^2 theta in [j, j + 1) / side) by `side` wedges of phi. The translation gradient
// sums how the value changes across each border between cells over the distance to the
// nearer of what the two cells see (a near surface's edge sweeps across the hemisphere
// fastest); the rotation gradient weighs each cell's value by tan(theta) towards the
// direction the normal turns to see it better.
#include <array>
#include <span>

#include "renderer/core/Vector.h"

namespace ribfarm::shading {

using core::Vec3f;

// A right-handed frame t, s, n about a unit normal n; phi runs from t towards s.
struct HemisphereFrame {
  Vec3f t, s, n;
  Vec3f along(float theta, float phi) const;  // the unit direction at polar angle theta, azimuth phi
};
HemisphereFrame hemisphereFrame(Vec3f n);

// What one cell's sample saw: the value along its direction and the distance to its hit
// (infinite where the ray escaped).
struct CellSample {
  Vec3f value;
  float distance;
};

// Per channel c of a gather's value (the cosine-weighted mean of what its rays see, E / pi):
// value(P + dP, N') ~ value + cross(N, N') . rotation[c] + dP . translation[c], dP in the
// tangent plane.
struct IrradianceGradients {
  std::array<Vec3f, 3> rotation{}, translation{};
};

// cells[j * side + k] is ring j, wedge k (phi in 2 pi [k, k + 1) / side). Distances below
// `nearest` count as `nearest` (a hit at the point itself would make the gradient infinite).
// Each channel's gradients are bounded by what the cells saw: across `radius` (how far the
// record is carried), or turned by a radian, it changes by at most its brightest cell's
// value, the most a mean of them can be, so the estimate's noise cannot carry a record far
// past anything in its hemisphere; a gradient that is not finite is zero.
IrradianceGradients irradianceGradients(const HemisphereFrame& frame, int side, std::span<const CellSample> cells,
                                        float nearest, float radius);

}  // namespace ribfarm::shading
