// RISpec 3.2 section 15.2: the geometric functions, and the transforms between named spaces
// (looked up once a batch: every point of a batch is on one object under one shader).
#include <cmath>
#include <cstring>
#include <optional>

#include "renderer/shading/FrameShading.h"
#include "renderer/shading/Illuminance.h"
#include "renderer/slexec/BuiltinAdapter.h"
#include "renderer/slexec/BuiltinOperations.h"

namespace ribfarm::slexec {
namespace {

using core::normalize;

std::optional<shading::Space> spaceNamed(Exec& x, int lane, const std::string& name) {
  if (name == "current" || name == "world") return shading::Space{};
  return x.ctx(lane).space(name, x.instance->shaderSpace);
}

enum class Kind { Point, Vector, Normal };

Vec3f carry(Kind k, const shading::Space& from, const shading::Space& to, Vec3f v) {
  switch (k) {
    case Kind::Point: return shading::transformPoint(from, to, v);
    case Kind::Vector: return shading::transformVector(from, to, v);
    case Kind::Normal: return shading::transformNormal(from, to, v);
  }
  return v;
}

Vec3f byMatrix(Kind k, const Matrix16& m, Vec3f v) {
  state::Matrix4 M = m.toMatrix4();
  switch (k) {
    case Kind::Point: return geometry::transformPoint(M, v);
    case Kind::Vector: return geometry::transformVector(M, v);
    case Kind::Normal: return geometry::transformNormal(M.inverse().value_or(state::Matrix4()), v);
  }
  return v;
}

// Whether `m` is the identity to the bit (no -0 among its zeros).
bool exactlyIdentity(const state::Matrix4& m) {
  const state::Matrix4 identity;
  return std::memcmp(m.elements().data(), identity.elements().data(), sizeof(double) * 16) == 0;
}

// transform(to, p), transform(from, to, p): between named spaces ("current" when not given).
template <Kind K, bool TwoSpaces>
void runTransform(Exec& x, const Instruction& in, Mask m) {
  const int lane0 = firstLane(m);
  std::optional<shading::Space> from = TwoSpaces ? spaceNamed(x, lane0, x.str(in.args[0])) : shading::Space{};
  std::optional<shading::Space> to = spaceNamed(x, lane0, x.str(in.args[TwoSpaces ? 1 : 0]));
  const int value = in.args[TwoSpaces ? 2 : 1];
  // A point carried into the current (world) space, as a march's samples are for their
  // lights: the identity's products give a finite point back with -0 made +0 (x 1 + y 0 +
  // z 0 + 0, w = 1), which is q + 0; other points take the full product.
  const bool pointIntoWorld = K == Kind::Point && from && to && exactlyIdentity(to->fromWorld);
  forResult(x, in, m, [&](int lane) {
    Vec3f v = x.v(value, lane);
    if (pointIntoWorld) {
      const Vec3f q = geometry::transformPoint(from->toWorld, v);
      if (std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)) {
        x.setV(in.dst, lane, {q.x + 0.f, q.y + 0.f, q.z + 0.f});
        return;
      }
    }
    x.setV(in.dst, lane, from && to ? carry(K, *from, *to, v) : v);  // an unknown space leaves it
  });
}

// transform(m, p): by a matrix; transform(from, m, p): from a named space, then by m.
template <Kind K, bool FromSpace>
void runTransformByMatrix(Exec& x, const Instruction& in, Mask m) {
  const int lane0 = firstLane(m);
  std::optional<shading::Space> from = FromSpace ? spaceNamed(x, lane0, x.str(in.args[0])) : shading::Space{};
  const int matrix = in.args[FromSpace ? 1 : 0], value = in.args[FromSpace ? 2 : 1];
  forResult(x, in, m, [&](int lane) {
    Vec3f v = x.v(value, lane);
    if (from) v = carry(K, *from, shading::Space{}, v);
    x.setV(in.dst, lane, byMatrix(K, x.m(matrix, lane), v));
  });
}

Vec3f rotateAbout(Vec3f p, float angle, Vec3f a, Vec3f b) {
  Vec3f axis = normalize(b - a);
  Vec3f q = p - a;
  float c = std::cos(angle), s = std::sin(angle);
  Vec3f r = q * c + cross(axis, q) * s + axis * (dot(axis, q) * (1 - c));
  return r + a;
}

float distanceToSegment(Vec3f a, Vec3f b, Vec3f p) {
  Vec3f ab = b - a;
  float len2 = dot(ab, ab);
  float t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.f, 1.f) : 0.f;
  return core::length(p - (a + ab * t));
}

void runFresnel(Exec& x, const Instruction& in, Mask m) {
  const bool directions = in.args.size() >= 7;
  forEachLane(m, [&](int lane) {
    shading::Fresnel f = shading::fresnel(normalize(x.v(in.args[0], lane)), normalize(x.v(in.args[1], lane)), x.f(in.args[2], lane));
    x.setF(in.args[3], lane, f.Kr);
    x.setF(in.args[4], lane, f.Kt);
    if (directions) {
      x.setV(in.args[5], lane, f.R);
      x.setV(in.args[6], lane, f.T);
    }
  });
}

}  // namespace

std::vector<BuiltinEntry> geometryBuiltins() {
  return {
      {"float xcomp(point)", lanewise<+[](Vec3f p) { return p.x; }>},
      {"float ycomp(point)", lanewise<+[](Vec3f p) { return p.y; }>},
      {"float zcomp(point)", lanewise<+[](Vec3f p) { return p.z; }>},
      {"void setxcomp(output point, float)", lanewise<+[](Vec3f* p, float v) { p->x = v; }>},
      {"void setycomp(output point, float)", lanewise<+[](Vec3f* p, float v) { p->y = v; }>},
      {"void setzcomp(output point, float)", lanewise<+[](Vec3f* p, float v) { p->z = v; }>},
      {"float length(vector)", lanewise<+[](Vec3f v) { return core::length(v); }>},
      {"vector normalize(vector)", lanewise<+[](Vec3f v) { return normalize(v); }>},
      {"normal normalize(normal)", lanewise<+[](Vec3f v) { return normalize(v); }>},
      {"float distance(point, point)", lanewise<+[](Vec3f a, Vec3f b) { return core::length(a - b); }>},
      {"float ptlined(point, point, point)", lanewise<distanceToSegment>},
      {"point rotate(point, float, point, point)", lanewise<rotateAbout>},
      {"vector faceforward(vector, vector)", lanewise<+[](Lane l, Vec3f n, Vec3f i) {
         return shading::faceforward(n, i, l.g().Ng);  // RISpec: judged by Ng
       }>},
      {"vector faceforward(vector, vector, vector)",
       lanewise<+[](Vec3f n, Vec3f i, Vec3f ref) { return shading::faceforward(n, i, ref); }>},
      {"vector reflect(vector, vector)", lanewise<+[](Vec3f i, Vec3f n) { return shading::reflect(i, n); }>},
      {"vector refract(vector, vector, float)", lanewise<+[](Vec3f i, Vec3f n, float eta) { return shading::refract(i, n, eta); }>},
      {"vector fresnel(vector, vector, float, output float, output float)", runFresnel},
      {"vector fresnel(vector, vector, float, output float, output float, output vector, output vector)", runFresnel},
      {"point transform(string, point)", runTransform<Kind::Point, false>},
      {"point transform(string, string, point)", runTransform<Kind::Point, true>},
      {"point transform(matrix, point)", runTransformByMatrix<Kind::Point, false>},
      {"point transform(string, matrix, point)", runTransformByMatrix<Kind::Point, true>},
      {"vector vtransform(string, vector)", runTransform<Kind::Vector, false>},
      {"vector vtransform(string, string, vector)", runTransform<Kind::Vector, true>},
      {"vector vtransform(matrix, vector)", runTransformByMatrix<Kind::Vector, false>},
      {"vector vtransform(string, matrix, vector)", runTransformByMatrix<Kind::Vector, true>},
      {"normal ntransform(string, normal)", runTransform<Kind::Normal, false>},
      {"normal ntransform(string, string, normal)", runTransform<Kind::Normal, true>},
      {"normal ntransform(matrix, normal)", runTransformByMatrix<Kind::Normal, false>},
      {"normal ntransform(string, matrix, normal)", runTransformByMatrix<Kind::Normal, true>},
      {"float depth(point)", lanewise<+[](Lane l, Vec3f p) { return l.ctx().frame().depth(p); }>},
  };
}

}  // namespace ribfarm::slexec
