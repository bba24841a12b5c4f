#pragma once
// 4x4 matrices in the RenderMan convention: left-handed space, points are row vectors
// multiplied on the left (p' = p * M), so `A * B` applies A first, then B. Concatenating a
// transform onto the current one therefore premultiplies it: CTM = M * CTM.
#include <array>
#include <optional>
#include <vector>

namespace ribfarm::state {

// RI_INFINITY and RI_EPSILON of ri.h.
inline constexpr float kRiInfinity = 1.0e38f;
inline constexpr float kRiEpsilon = 1.0e-10f;

struct Point3 {
  double x = 0, y = 0, z = 0;
  bool operator==(const Point3&) const = default;
};

class Matrix4 {
 public:
  Matrix4();  // identity
  // Row-major, in the order RIB writes a matrix (the translation is in elements 12..14).
  explicit Matrix4(const std::array<double, 16>& rowMajor) : m_(rowMajor) {}
  static Matrix4 fromFloats(const float* sixteen);

  double operator()(int row, int col) const { return m_[size_t(row * 4 + col)]; }
  double& operator()(int row, int col) { return m_[size_t(row * 4 + col)]; }
  const std::array<double, 16>& elements() const { return m_; }

  Matrix4 operator*(const Matrix4& o) const;
  bool operator==(const Matrix4&) const = default;
  bool isIdentity() const;

  // nullopt when the matrix is singular.
  std::optional<Matrix4> inverse() const;
  // p * M followed by the homogeneous divide.
  Point3 transformPoint(const Point3& p) const;
  // p * M without the divide: the w a projection leaves (positive in front of the eye).
  double homogeneousW(const Point3& p) const;

 private:
  std::array<double, 16> m_;
};

// The RI transformation requests as matrices (angles in degrees).
Matrix4 translateMatrix(double dx, double dy, double dz);
Matrix4 scaleMatrix(double sx, double sy, double sz);
Matrix4 rotateMatrix(double angle, double ax, double ay, double az);
// Shears along d2 so that d1 turns by `angle` toward d2. nullopt when the angle would turn
// d1 past d2 (or away past -d2), which RISpec leaves undefined.
std::optional<Matrix4> skewMatrix(double angle, double dx1, double dy1, double dz1, double dx2, double dy2,
                                  double dz2);
// RiPerspective: projects onto z = 1 with the given full field of view.
Matrix4 perspectiveMatrix(double fovDegrees);

// A transform that may move during the shutter interval: one matrix per motion time.
// Static transforms have one matrix and no times.
struct TransformSamples {
  std::vector<float> times;
  std::vector<Matrix4> matrices{Matrix4()};

  bool moving() const { return matrices.size() > 1; }
  const Matrix4& first() const { return matrices.front(); }
  // Every sample premultiplied by m (a concatenation in RISpec order).
  void concatenate(const Matrix4& m);
  // Each sample followed by m: m's space becomes the destination (object-to-camera -> world).
  TransformSamples followedBy(const Matrix4& m) const;
  bool operator==(const TransformSamples&) const = default;
};

}  // namespace ribfarm::state
