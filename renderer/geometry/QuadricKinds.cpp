// The seven RISpec quadrics (section 5.3) as QuadricSurfaces. Negative radii describe the
// same surfaces as their magnitudes; the normals point away from the axis either way.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "renderer/geometry/QuadricRoots.h"
#include "renderer/geometry/QuadricSurface.h"

namespace ribfarm::geometry {

namespace {

// The roots of a s^2 + b s + c in [lo, hi], ascending.
int quadraticRoots(double a, double b, double c, double lo, double hi, double out[4]) {
  double r[2];
  int n = solveQuadratic(a, b, c, r), count = 0;
  for (int i = 0; i < n; ++i)
    if (r[i] >= lo && r[i] <= hi) out[count++] = r[i];
  return count;
}

// Where the ray meets the plane z = h, if in [lo, hi].
int planeRoot(const ObjectRay& ray, double h, double lo, double hi, double out[4]) {
  if (ray.d.z == 0) return 0;
  double s = (h - ray.o.z) / ray.d.z;
  if (!(s >= lo && s <= hi)) return 0;
  out[0] = s;
  return 1;
}

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Sphere radius zmin zmax thetamax: v runs along the latitude from the first-given zmin to
// zmax, whichever is larger, both clipped to [-r, r].
class Sphere final : public QuadricSurface {
 public:
  Sphere(float radius, float zmin, float zmax, float thetamax) : QuadricSurface(thetamax), r_(std::abs(radius)) {
    float za = std::clamp(zmin, -r_, r_), zb = std::clamp(zmax, -r_, r_);
    zlo_ = std::min(za, zb);
    zhi_ = std::max(za, zb);
    latitude_ = r_ > 0 ? AngleRange{float(std::asin(za / r_)), float(std::asin(zb / r_) - std::asin(za / r_))}
                       : AngleRange{};
  }
  int roots(const ObjectRay& ray, double lo, double hi, double out[4]) const override {
    return quadraticRoots(1, 2 * dot(ray.o, ray.d), dot(ray.o, ray.o) - double(r_) * r_, lo, hi, out);
  }
  std::optional<QuadricUV> locate(const Vec3d& p) const override {
    if (!(p.z >= zlo_ && p.z <= zhi_)) return std::nullopt;
    std::optional<double> u = sweepU(std::atan2(p.y, p.x));
    if (!u) return std::nullopt;
    double latitude = std::asin(std::clamp(p.z / r_, -1.0, 1.0));
    return QuadricUV{*u, clamp01((latitude - latitude_.start) / latitude_.extent)};
  }
  QuadricFrame frame(double u, double v) const override {
    // Each once: calls that may set errno are not merged by the compiler.
    const double phi = sweepPhi(u), latitude = latitude_.at(v);
    const double cp = std::cos(phi), sp = std::sin(phi), cl = std::cos(latitude), sl = std::sin(latitude);
    Vec3d N{cl * cp, cl * sp, sl};
    Vec3d P = N * r_;
    Vec3d dPdv = Vec3d{-sl * cp, -sl * sp, cl} * (double(r_) * latitude_.extent);
    return {P, sweepTangent(P), dPdv, N};
  }

 private:
  bool profileDegenerate() const override { return latitude_.extent == 0; }
  ProfileExtent extent() const override { return {r_ * latitude_.cosSinRange()[1], zlo_, zhi_}; }

  float r_, zlo_, zhi_;
  AngleRange latitude_;
};

// Cylinder radius zmin zmax thetamax.
class Cylinder final : public QuadricSurface {
 public:
  Cylinder(float radius, float zmin, float zmax, float thetamax)
      : QuadricSurface(thetamax), r_(std::abs(radius)), z0_(zmin), z1_(zmax) {}
  int roots(const ObjectRay& ray, double lo, double hi, double out[4]) const override {
    const Vec3d &o = ray.o, &d = ray.d;
    return quadraticRoots(d.x * d.x + d.y * d.y, 2 * (o.x * d.x + o.y * d.y), o.x * o.x + o.y * o.y - double(r_) * r_,
                          lo, hi, out);
  }
  std::optional<QuadricUV> locate(const Vec3d& p) const override {
    std::optional<double> v = along(p.z, z0_, z1_), u = sweepU(std::atan2(p.y, p.x));
    if (!u || !v) return std::nullopt;
    return QuadricUV{*u, *v};
  }
  QuadricFrame frame(double u, double v) const override {
    double phi = sweepPhi(u);
    Vec3d N{std::cos(phi), std::sin(phi), 0};
    Vec3d P{r_ * N.x, r_ * N.y, z0_ + v * (double(z1_) - z0_)};
    return {P, sweepTangent(P), Vec3d{0, 0, double(z1_) - z0_}, N};
  }

 private:
  bool profileDegenerate() const override { return r_ == 0 || z0_ == z1_; }
  ProfileExtent extent() const override { return {r_, std::min(z0_, z1_), std::max(z0_, z1_)}; }

  float r_, z0_, z1_;
};

// Cone height radius thetamax: the base circle at z = 0, v = 1 at the apex z = height.
class Cone final : public QuadricSurface {
 public:
  Cone(float height, float radius, float thetamax) : QuadricSurface(thetamax), h_(height), r_(std::abs(radius)) {}
  int roots(const ObjectRay& ray, double lo, double hi, double out[4]) const override {
    // x^2 + y^2 = k (z - h)^2
    const Vec3d &o = ray.o, &d = ray.d;
    double k = (double(r_) / h_) * (double(r_) / h_), w = o.z - h_;
    return quadraticRoots(d.x * d.x + d.y * d.y - k * d.z * d.z, 2 * (o.x * d.x + o.y * d.y - k * d.z * w),
                          o.x * o.x + o.y * o.y - k * w * w, lo, hi, out);
  }
  std::optional<QuadricUV> locate(const Vec3d& p) const override {
    std::optional<double> v = along(p.z, 0, h_), u = sweepU(std::atan2(p.y, p.x));
    if (!u || !v) return std::nullopt;
    return QuadricUV{*u, *v};
  }
  QuadricFrame frame(double u, double v) const override {
    double phi = sweepPhi(u), c = std::cos(phi), s = std::sin(phi), rho = (1 - v) * r_;
    Vec3d P{rho * c, rho * s, v * h_};
    // In the (rho, z) plane the side runs along (-r, h); (|h|, r sign h) is its outward normal.
    double h = std::abs(h_), l = std::hypot(double(h_), double(r_));
    Vec3d N{h * c / l, h * s / l, std::copysign(double(r_), double(h_)) / l};
    return {P, sweepTangent(P), Vec3d{-r_ * c, -r_ * s, double(h_)}, N};
  }

 private:
  bool profileDegenerate() const override { return r_ == 0 || h_ == 0; }
  ProfileExtent extent() const override { return {r_, std::min(0.0f, h_), std::max(0.0f, h_)}; }

  float h_, r_;
};

// Paraboloid rmax zmin zmax thetamax: radius rmax sqrt(z / zmax) for z from zmin to zmax.
class Paraboloid final : public QuadricSurface {
 public:
  Paraboloid(float rmax, float zmin, float zmax, float thetamax)
      : QuadricSurface(thetamax), r_(std::abs(rmax)), z0_(zmin), z1_(zmax) {}
  int roots(const ObjectRay& ray, double lo, double hi, double out[4]) const override {
    // x^2 + y^2 = k z
    const Vec3d &o = ray.o, &d = ray.d;
    double k = k_();
    return quadraticRoots(d.x * d.x + d.y * d.y, 2 * (o.x * d.x + o.y * d.y) - k * d.z,
                          o.x * o.x + o.y * o.y - k * o.z, lo, hi, out);
  }
  std::optional<QuadricUV> locate(const Vec3d& p) const override {
    std::optional<double> v = along(p.z, z0_, z1_), u = sweepU(std::atan2(p.y, p.x));
    if (!u || !v) return std::nullopt;
    return QuadricUV{*u, *v};
  }
  QuadricFrame frame(double u, double v) const override {
    double phi = sweepPhi(u), c = std::cos(phi), s = std::sin(phi);
    double z = z0_ + v * (double(z1_) - z0_), rho = r_ * std::sqrt(std::max(0.0, z / z1_));
    Vec3d P{rho * c, rho * s, z};
    // drho/dz = rho / 2z is infinite at the apex, where the parametrisation is singular
    // anyway (dP/du = 0): keep it finite there.
    double slope = rho > 0 ? rho / (2 * z) : 0;
    Vec3d dPdv = Vec3d{slope * c, slope * s, 1} * (double(z1_) - z0_);
    // The gradient of x^2 + y^2 - k z: its radial part 2 rho is never negative.
    Vec3d g{2 * P.x, 2 * P.y, -k_()};
    return {P, sweepTangent(P), dPdv, g * (1 / std::sqrt(dot(g, g)))};
  }

 private:
  double k_() const { return double(r_) * r_ / z1_; }
  bool profileDegenerate() const override { return r_ == 0 || z1_ == 0 || z0_ == z1_; }
  ProfileExtent extent() const override {
    return {r_ * std::sqrt(std::max(1.0, double(z0_) / z1_)), std::min(z0_, z1_), std::max(z0_, z1_)};
  }

  float r_, z0_, z1_;
};

// Disk height radius thetamax: v = 0 on the rim, 1 at the centre; the normal is +z.
class Disk final : public QuadricSurface {
 public:
  Disk(float height, float radius, float thetamax) : QuadricSurface(thetamax), h_(height), r_(std::abs(radius)) {}
  int roots(const ObjectRay& ray, double lo, double hi, double out[4]) const override {
    return planeRoot(ray, h_, lo, hi, out);
  }
  std::optional<QuadricUV> locate(const Vec3d& p) const override {
    double rho = std::hypot(p.x, p.y);
    std::optional<double> u = sweepU(std::atan2(p.y, p.x));
    if (!u || !(rho <= r_)) return std::nullopt;
    return QuadricUV{*u, clamp01(1 - rho / r_)};
  }
  QuadricFrame frame(double u, double v) const override {
    double phi = sweepPhi(u), c = std::cos(phi), s = std::sin(phi), rho = (1 - v) * r_;
    Vec3d P{rho * c, rho * s, double(h_)};
    return {P, sweepTangent(P), Vec3d{-r_ * c, -r_ * s, 0}, Vec3d{0, 0, 1}};
  }

 private:
  bool profileDegenerate() const override { return r_ == 0; }
  ProfileExtent extent() const override { return {r_, h_, h_}; }

  float h_, r_;
};

// Hyperboloid point1 point2 thetamax: the segment from point1 (v = 0) to point2 (v = 1)
// swept about z. A horizontal segment sweeps a flat ring.
class Hyperboloid final : public QuadricSurface {
 public:
  Hyperboloid(std::span<const float> p1, std::span<const float> p2, float thetamax)
      : QuadricSurface(thetamax), p1_{p1[0], p1[1], p1[2]}, p2_{p2[0], p2[1], p2[2]} {}
  int roots(const ObjectRay& ray, double lo, double hi, double out[4]) const override {
    Vec3d p1 = point1(), e = point2() - p1;
    if (e.z == 0) return planeRoot(ray, p1.z, lo, hi, out);
    // Along the ray the profile point at the ray's height is A + s B (in xy); the ray's
    // distance from the axis must equal that point's.
    const Vec3d &o = ray.o, &d = ray.d;
    double v0 = (o.z - p1.z) / e.z, vs = d.z / e.z;
    double ax = p1.x + v0 * e.x, ay = p1.y + v0 * e.y, bx = vs * e.x, by = vs * e.y;
    return quadraticRoots(d.x * d.x + d.y * d.y - bx * bx - by * by, 2 * (o.x * d.x + o.y * d.y - ax * bx - ay * by),
                          o.x * o.x + o.y * o.y - ax * ax - ay * ay, lo, hi, out);
  }
  std::optional<QuadricUV> locate(const Vec3d& p) const override {
    Vec3d p1 = point1(), e = point2() - p1;
    double candidates[2];
    int n = 0;
    if (e.z != 0) {
      if (std::optional<double> v = along(p.z, p1.z, p1.z + e.z)) candidates[n++] = *v;
    } else {
      // A flat ring: the profile points at the hit's distance from the axis (up to two).
      double r[2];
      int found = solveQuadratic(e.x * e.x + e.y * e.y, 2 * (p1.x * e.x + p1.y * e.y),
                                 p1.x * p1.x + p1.y * p1.y - p.x * p.x - p.y * p.y, r);
      for (int i = 0; i < found; ++i)
        if (r[i] >= 0 && r[i] <= 1) candidates[n++] = r[i];
    }
    for (int i = 0; i < n; ++i) {
      double v = candidates[i];
      Vec3d L = p1 + e * v;
      // The sweep turned the profile point L onto p.
      if (std::optional<double> u = sweepU(std::atan2(p.y, p.x) - std::atan2(L.y, L.x))) return QuadricUV{*u, v};
    }
    return std::nullopt;
  }
  QuadricFrame frame(double u, double v) const override {
    double phi = sweepPhi(u), c = std::cos(phi), s = std::sin(phi);
    Vec3d p1 = point1(), e = point2() - p1, L = p1 + e * v;
    Vec3d P{L.x * c - L.y * s, L.x * s + L.y * c, L.z};
    Vec3d dPdv{e.x * c - e.y * s, e.x * s + e.y * c, e.z};
    // On the axis the sweep direction is that of a point just off it.
    Vec3d turn = P.x == 0 && P.y == 0 ? Vec3d{-s, c, 0} : Vec3d{-P.y, P.x, 0};
    Vec3d n = cross(turn, dPdv);
    double radial = n.x * P.x + n.y * P.y;
    if (radial < 0 || (radial == 0 && n.z < 0)) n = -n;  // away from the axis; +z on a flat ring
    double l = std::sqrt(dot(n, n));
    return {P, sweepTangent(P), dPdv, l > 0 ? n * (1 / l) : Vec3d{0, 0, 1}};
  }

 private:
  Vec3d point1() const { return {p1_[0], p1_[1], p1_[2]}; }
  Vec3d point2() const { return {p2_[0], p2_[1], p2_[2]}; }
  bool profileDegenerate() const override {
    return p1_ == p2_ || (p1_[0] == 0 && p1_[1] == 0 && p2_[0] == 0 && p2_[1] == 0);
  }
  ProfileExtent extent() const override {
    return {std::max(std::hypot(p1_[0], p1_[1]), std::hypot(p2_[0], p2_[1])), std::min(p1_[2], p2_[2]),
            std::max(p1_[2], p2_[2])};
  }

  std::array<float, 3> p1_, p2_;
};

// Torus majorradius minorradius phimin phimax thetamax: the circle of the minor radius
// around (majorradius, 0, 0) in the xz plane, from phimin to phimax (v), swept about z.
class Torus final : public QuadricSurface {
 public:
  Torus(float major, float minor, float phimin, float phimax, float thetamax)
      : QuadricSurface(thetamax), R_(major), r_(minor), tube_(AngleRange::degrees(phimin, phimax)) {}
  int roots(const ObjectRay& ray, double lo, double hi, double out[4]) const override {
    // Only inside the bounding sphere can the quartic's roots be hits; it also makes the
    // search interval finite. The margin keeps a root on the sphere from rounding out.
    double bound = (std::abs(double(R_)) + std::abs(double(r_))) * (1 + 1e-7), sphere[2];
    if (solveQuadratic(1, 2 * dot(ray.o, ray.d), dot(ray.o, ray.o) - bound * bound, sphere) < 2) return 0;
    lo = std::max(lo, sphere[0]);
    hi = std::min(hi, sphere[1]);
    const Vec3d &o = ray.o, &d = ray.d;
    double R2 = double(R_) * R_, K = dot(o, o) + R2 - double(r_) * r_, od = dot(o, d);
    double dxy = d.x * d.x + d.y * d.y, oxy = o.x * o.x + o.y * o.y, odxy = o.x * d.x + o.y * d.y;
    // (|P|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2) along P = o + s d, |d| = 1.
    double c[5] = {K * K - 4 * R2 * oxy, 4 * od * K - 8 * R2 * odxy, 4 * od * od + 2 * K - 4 * R2 * dxy, 4 * od, 1};
    return polynomialRoots(c, lo, hi, out);
  }
  std::optional<QuadricUV> locate(const Vec3d& p) const override {
    // The tube centre is at signed distance R along phi; a point at distance rho from the
    // axis lies on the circle at phi (signed distance rho) or at phi + pi (-rho), which
    // only a self-intersecting torus (r > R) or a negative R reaches.
    double rho = std::hypot(p.x, p.y), phi = std::atan2(p.y, p.x), r2 = double(r_) * r_;
    auto residual = [&](double signedRho) { return std::abs((signedRho - R_) * (signedRho - R_) + p.z * p.z - r2); };
    std::array<double, 2> sides{rho, -rho};
    if (residual(-rho) < residual(rho)) std::swap(sides[0], sides[1]);
    for (int i = 0; i < 2; ++i) {
      double side = sides[size_t(i)];
      if (i == 1 && !(residual(side) <= 1e-6 * r2)) break;
      std::optional<double> u = sweepU(side < 0 ? phi + std::numbers::pi : phi);
      std::optional<double> v = tube_.fraction(std::atan2(p.z / r_, (side - R_) / r_));
      if (u && v) return QuadricUV{*u, *v};
    }
    return std::nullopt;
  }
  QuadricFrame frame(double u, double v) const override {
    double phi = sweepPhi(u), psi = tube_.at(v), c = std::cos(phi), s = std::sin(phi);
    const double cpsi = std::cos(psi), spsi = std::sin(psi);  // once each, as in Sphere::frame
    double w = R_ + r_ * cpsi;
    Vec3d P{w * c, w * s, r_ * spsi};
    Vec3d dPdv = Vec3d{-spsi * c, -spsi * s, cpsi} * (double(r_) * tube_.extent);
    Vec3d N = Vec3d{cpsi * c, cpsi * s, spsi} * (r_ < 0 ? -1.0 : 1.0);
    return {P, sweepTangent(P), dPdv, N};
  }

 private:
  bool profileDegenerate() const override { return r_ == 0 || tube_.extent == 0; }
  ProfileExtent extent() const override {
    auto [cmin, cmax, smin, smax] = tube_.cosSinRange();
    return {std::max(std::abs(R_ + r_ * cmin), std::abs(R_ + r_ * cmax)), std::min(r_ * smin, r_ * smax),
            std::max(r_ * smin, r_ * smax)};
  }

  float R_, r_;
  AngleRange tube_;
};

}  // namespace

std::unique_ptr<QuadricSurface> makeQuadricSurface(const rib::Request& q) {
  return makeQuadricSurface(q.id, quadricArguments(q));
}

std::vector<float> quadricArguments(const rib::Request& q) {
  std::vector<float> out;
  for (const rib::Arg& a : q.args) {
    if (const float* f = std::get_if<float>(&a)) out.push_back(*f);
    if (const rib::FloatArray* fs = std::get_if<rib::FloatArray>(&a)) out.insert(out.end(), fs->begin(), fs->end());
  }
  return out;
}

std::unique_ptr<QuadricSurface> makeQuadricSurface(rib::RequestId kind, std::span<const float> a) {
  using rib::RequestId;
  const auto counted = [&](size_t n) { return a.size() == n; };
  switch (kind) {
    case RequestId::Sphere:
      if (counted(4)) return std::make_unique<Sphere>(a[0], a[1], a[2], a[3]);
      break;
    case RequestId::Cylinder:
      if (counted(4)) return std::make_unique<Cylinder>(a[0], a[1], a[2], a[3]);
      break;
    case RequestId::Cone:
      if (counted(3)) return std::make_unique<Cone>(a[0], a[1], a[2]);
      break;
    case RequestId::Paraboloid:
      if (counted(4)) return std::make_unique<Paraboloid>(a[0], a[1], a[2], a[3]);
      break;
    case RequestId::Disk:
      if (counted(3)) return std::make_unique<Disk>(a[0], a[1], a[2]);
      break;
    case RequestId::Hyperboloid:
      if (counted(7)) return std::make_unique<Hyperboloid>(a.subspan(0, 3), a.subspan(3, 3), a[6]);
      break;
    case RequestId::Torus:
      if (counted(5)) return std::make_unique<Torus>(a[0], a[1], a[2], a[3], a[4]);
      break;
    default: break;
  }
  return nullptr;
}

}  // namespace ribfarm::geometry
