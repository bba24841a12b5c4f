#pragma once
// Three-component float vectors for points, vectors, normals and RGB colours in the
// renderer's hot paths (the graphics state keeps doubles; the renderer works in float, as
// Embree does).
#include <cmath>

#include "Transform.h"

namespace ribfarm::render {

struct Vec3f {
  float x = 0, y = 0, z = 0;

  constexpr Vec3f() = default;
  constexpr Vec3f(float a, float b, float c) : x(a), y(b), z(c) {}
  constexpr float operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
  constexpr Vec3f operator+(Vec3f o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3f operator-(Vec3f o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3f operator-() const { return {-x, -y, -z}; }
  constexpr Vec3f operator*(float s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3f operator*(Vec3f o) const { return {x * o.x, y * o.y, z * o.z}; }  // component-wise (colours)
  constexpr Vec3f operator/(float s) const { return {x / s, y / s, z / s}; }
  Vec3f& operator+=(Vec3f o) { return *this = *this + o; }
  Vec3f& operator*=(float s) { return *this = *this * s; }
  constexpr bool operator==(const Vec3f&) const = default;
};

constexpr Vec3f operator*(float s, Vec3f v) { return v * s; }
constexpr float dot(Vec3f a, Vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3f cross(Vec3f a, Vec3f b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float length(Vec3f v) { return std::sqrt(dot(v, v)); }
// The unit vector along v; v itself when it is zero (degenerate geometry must not make NaNs).
inline Vec3f normalize(Vec3f v) {
  float l = length(v);
  return l > 0 ? v / l : v;
}

// Points, directions and normals through a RenderMan (row-vector) matrix.
inline Vec3f transformPoint(const state::Matrix4& m, Vec3f p) {
  state::Point3 q = m.transformPoint({p.x, p.y, p.z});
  return {float(q.x), float(q.y), float(q.z)};
}
inline Vec3f transformVector(const state::Matrix4& m, Vec3f v) {
  return {float(v.x * m(0, 0) + v.y * m(1, 0) + v.z * m(2, 0)), float(v.x * m(0, 1) + v.y * m(1, 1) + v.z * m(2, 1)),
          float(v.x * m(0, 2) + v.y * m(1, 2) + v.z * m(2, 2))};
}
// Normals go through the inverse transpose: with row vectors, n' = inverse(M) * n (column use).
inline Vec3f transformNormal(const state::Matrix4& inverseM, Vec3f n) {
  return {float(inverseM(0, 0) * n.x + inverseM(0, 1) * n.y + inverseM(0, 2) * n.z),
          float(inverseM(1, 0) * n.x + inverseM(1, 1) * n.y + inverseM(1, 2) * n.z),
          float(inverseM(2, 0) * n.x + inverseM(2, 1) * n.y + inverseM(2, 2) * n.z)};
}

// The determinant of the linear part, and the mean scale factor it implies (widths of points
// and curves are in object space and scale with the transform).
inline double determinant3(const state::Matrix4& m) {
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}
inline float meanScale(const state::Matrix4& m) { return float(std::cbrt(std::fabs(determinant3(m)))); }

}  // namespace ribfarm::render
