#pragma once
// Three-component float vectors for points, vectors, normals and RGB colours in the
// renderer's hot paths (the graphics state keeps doubles; the renderer works in float, as
// Embree does).
#include <cmath>

namespace ribfarm::core {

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
inline bool finite(Vec3f v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace ribfarm::core
