#include "renderer/state/Transform.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ribfarm::state {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

struct Vec3 {
  double x, y, z;
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
  double length() const { return std::sqrt(dot(*this)); }
  Vec3 normalized() const { return *this * (1.0 / length()); }
};

}  // namespace

Matrix4::Matrix4() : m_{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1} {}

Matrix4 Matrix4::fromFloats(const float* sixteen) {
  std::array<double, 16> a;
  for (size_t i = 0; i < 16; ++i) a[i] = sixteen[i];
  return Matrix4(a);
}

Matrix4 Matrix4::operator*(const Matrix4& o) const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += (*this)(i, k) * o(k, j);
      r(i, j) = s;
    }
  return r;
}

bool Matrix4::isIdentity() const { return *this == Matrix4(); }

std::optional<Matrix4> Matrix4::inverse() const {
  // Gauss-Jordan elimination with partial pivoting on [M | I].
  std::array<std::array<double, 8>, 4> a;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a[size_t(i)][size_t(j)] = (*this)(i, j);
      a[size_t(i)][size_t(j + 4)] = i == j ? 1.0 : 0.0;
    }
  for (size_t col = 0; col < 4; ++col) {
    size_t pivot = col;
    for (size_t r = col + 1; r < 4; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    if (std::fabs(a[pivot][col]) < 1e-300) return std::nullopt;
    std::swap(a[col], a[pivot]);
    double inv = 1.0 / a[col][col];
    for (double& v : a[col]) v *= inv;
    for (size_t r = 0; r < 4; ++r) {
      if (r == col || a[r][col] == 0.0) continue;
      double f = a[r][col];
      for (size_t c = 0; c < 8; ++c) a[r][c] -= f * a[col][c];
    }
  }
  Matrix4 out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out(i, j) = a[size_t(i)][size_t(j + 4)];
  return out;
}

Point3 Matrix4::transformPoint(const Point3& p) const {
  double x = p.x * m_[0] + p.y * m_[4] + p.z * m_[8] + m_[12];
  double y = p.x * m_[1] + p.y * m_[5] + p.z * m_[9] + m_[13];
  double z = p.x * m_[2] + p.y * m_[6] + p.z * m_[10] + m_[14];
  double w = homogeneousW(p);
  if (w != 1.0 && w != 0.0) return {x / w, y / w, z / w};
  return {x, y, z};
}

double Matrix4::homogeneousW(const Point3& p) const { return p.x * m_[3] + p.y * m_[7] + p.z * m_[11] + m_[15]; }

Matrix4 translateMatrix(double dx, double dy, double dz) {
  Matrix4 m;
  m(3, 0) = dx;
  m(3, 1) = dy;
  m(3, 2) = dz;
  return m;
}

Matrix4 scaleMatrix(double sx, double sy, double sz) {
  Matrix4 m;
  m(0, 0) = sx;
  m(1, 1) = sy;
  m(2, 2) = sz;
  return m;
}

Matrix4 rotateMatrix(double angle, double ax, double ay, double az) {
  Vec3 a{ax, ay, az};
  if (a.length() == 0) return Matrix4();
  a = a.normalized();
  double s = std::sin(radians(angle)), c = std::cos(radians(angle)), t = 1 - c;
  // The transpose of the column-vector axis-angle matrix: Rotate 90 0 0 1 takes x to y.
  return Matrix4({t * a.x * a.x + c, t * a.x * a.y + s * a.z, t * a.x * a.z - s * a.y, 0,
                  t * a.x * a.y - s * a.z, t * a.y * a.y + c, t * a.y * a.z + s * a.x, 0,
                  t * a.x * a.z + s * a.y, t * a.y * a.z - s * a.x, t * a.z * a.z + c, 0,
                  0, 0, 0, 1});
}

std::optional<Matrix4> skewMatrix(double angle, double dx1, double dy1, double dz1, double dx2, double dy2,
                                  double dz2) {
  Vec3 d1{dx1, dy1, dz1}, d2{dx2, dy2, dz2};
  if (d1.length() == 0 || d2.length() == 0) return std::nullopt;
  d1 = d1.normalized();
  d2 = d2.normalized();
  double between = std::acos(std::clamp(d1.dot(d2), -1.0, 1.0));
  double turn = radians(angle);
  if (turn >= between || turn <= between - std::numbers::pi) return std::nullopt;
  // e: the unit direction perpendicular to d2 in the plane of d1 and d2. Points move along
  // d2 by k times their e component; k makes d1 end at angle (between - turn) from d2.
  Vec3 perpendicular = d1 - d2 * d1.dot(d2);
  if (perpendicular.length() < 1e-12) return std::nullopt;
  Vec3 e = perpendicular.normalized();
  double k = 1.0 / std::tan(between - turn) - 1.0 / std::tan(between);
  Matrix4 m;
  const double ev[3] = {e.x, e.y, e.z}, dv[3] = {d2.x, d2.y, d2.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) += k * ev[i] * dv[j];
  return m;
}

Matrix4 perspectiveMatrix(double fovDegrees) {
  double d = 1.0 / std::tan(radians(fovDegrees) / 2);
  return Matrix4({d, 0, 0, 0, 0, d, 0, 0, 0, 0, 1, 1, 0, 0, -1, 0});
}

void TransformSamples::concatenate(const Matrix4& m) {
  for (Matrix4& sample : matrices) sample = m * sample;
}

TransformSamples TransformSamples::followedBy(const Matrix4& m) const {
  TransformSamples out = *this;
  for (Matrix4& sample : out.matrices) sample = sample * m;
  return out;
}

}  // namespace ribfarm::state
