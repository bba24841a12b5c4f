#pragma once
// The object-space geometry of the RISpec quadrics (section 5.3): surfaces of revolution
// about z, swept from phi = 0 to thetamax, with u = phi / thetamax and v along the profile.
// Each kind (QuadricKinds.cpp) solves its implicit equation and maps points to (u, v) and
// back; this base holds what they share: the sweep and its clipping, and the bounds.
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "renderer/core/Vector.h"
#include "renderer/rib/Request.h"

namespace ribfarm::geometry {

struct Vec3d {
  double x = 0, y = 0, z = 0;
  Vec3d operator+(Vec3d o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3d operator-(Vec3d o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3d operator-() const { return {-x, -y, -z}; }
  Vec3d operator*(double s) const { return {x * s, y * s, z * s}; }
};
inline double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3d cross(Vec3d a, Vec3d b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline core::Vec3f toFloat(Vec3d v) { return {float(v.x), float(v.y), float(v.z)}; }

// An arc of angles from `start` through `extent` radians (negative: clockwise), |extent| <= 2 pi.
struct AngleRange {
  float start = 0, extent = 0;

  // The arc from startDegrees to endDegrees, at most one full turn either way.
  static AngleRange degrees(double startDegrees, double endDegrees);
  // Where angle a lies along the arc, as a fraction in [0, 1]; nullopt outside it.
  std::optional<double> fraction(double a) const;
  double at(double fraction) const { return start + fraction * double(extent); }
  // The extremes of cos and sin over the arc: {min cos, max cos, min sin, max sin}.
  std::array<double, 4> cosSinRange() const;
};

// A ray in object space with a unit direction; its origin is near the surface so that the
// polynomial coefficients stay small (Quadric.cpp moves it there).
struct ObjectRay {
  Vec3d o, d;
};

// A surface point and its derivatives in object space. N is unit length and points away
// from the axis (the tube's centre circle for the torus), as Shape.h requires.
struct QuadricFrame {
  Vec3d P, dPdu, dPdv, N;
};

struct QuadricUV {
  double u = 0, v = 0;
};

class QuadricSurface {
 public:
  explicit QuadricSurface(double thetamaxDegrees) : sweep_(AngleRange::degrees(0, thetamaxDegrees)) {}
  virtual ~QuadricSurface() = default;

  // True when there is no area to hit: zero sweep, zero radius, an empty profile.
  bool degenerate() const { return sweep_.extent == 0 || profileDegenerate(); }
  // The ray parameters in [lo, hi] where the ray meets the whole surface of revolution,
  // before the sweep and the profile's range clip it; ascending, at most 4.
  virtual int roots(const ObjectRay& ray, double lo, double hi, double out[4]) const = 0;
  // The parameters of a point on the whole surface; nullopt where the clipping removes it.
  virtual std::optional<QuadricUV> locate(const Vec3d& p) const = 0;
  virtual QuadricFrame frame(double u, double v) const = 0;
  // The object-space box {xmin, ymin, zmin, xmax, ymax, zmax} of the clipped surface.
  std::array<double, 6> bounds() const;

 protected:
  // How far the profile reaches from the axis, and its z range.
  struct ProfileExtent {
    double radius = 0, zmin = 0, zmax = 0;
  };
  virtual bool profileDegenerate() const = 0;
  virtual ProfileExtent extent() const = 0;

  // The sweep parameter of a point at angle phi about z.
  std::optional<double> sweepU(double phi) const { return sweep_.fraction(phi); }
  double sweepPhi(double u) const { return sweep_.at(u); }
  // dP/du: the sweep turns the point about z through thetamax.
  Vec3d sweepTangent(const Vec3d& P) const { return Vec3d{-P.y, P.x, 0} * double(sweep_.extent); }
  // Where x lies from x0 to x1 (either order) as a fraction in [0, 1]; nullopt outside.
  static std::optional<double> along(double x, double x0, double x1);

 private:
  AngleRange sweep_;
};

// The surface of a quadric request (a primitive of the quadric family in Requests.ri);
// nullptr for any other request.
std::unique_ptr<QuadricSurface> makeQuadricSurface(const rib::Request& request);

// A quadric request's arguments as numbers in their order (Hyperboloid's points as three
// each): what deformation motion blur blends between motion samples.
std::vector<float> quadricArguments(const rib::Request& request);
// The surface of the quadric kind `kind` with `arguments` as quadricArguments lists them;
// nullptr for another kind or another count.
std::unique_ptr<QuadricSurface> makeQuadricSurface(rib::RequestId kind, std::span<const float> arguments);

}  // namespace ribfarm::geometry
