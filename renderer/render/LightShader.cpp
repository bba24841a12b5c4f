#include "LightShader.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "ShaderParams.h"

namespace ribfarm::render {
namespace {

float smoothstep(float a, float b, float x) {
  if (a == b) return x < a ? 0.f : 1.f;
  float t = std::fmin(1.f, std::fmax(0.f, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
}

class AmbientLight final : public LightShader {
 public:
  explicit AmbientLight(const ShaderParams& p) : cl_(p.triple("lightcolor", {1, 1, 1}) * p.number("intensity", 1)) {}
  LightSample illuminate(Vec3f) const override { return {{}, cl_, true, 0}; }

 private:
  Vec3f cl_;
};

class DistantLight final : public LightShader {
 public:
  DistantLight(const ShaderParams& p, const state::Matrix4& shaderToWorld)
      : cl_(p.triple("lightcolor", {1, 1, 1}) * p.number("intensity", 1)) {
    Vec3f from = transformPoint(shaderToWorld, p.triple("from", {0, 0, 0}));
    Vec3f to = transformPoint(shaderToWorld, p.triple("to", {0, 0, 1}));
    direction_ = normalize(to - from);
  }
  LightSample illuminate(Vec3f) const override {
    return {direction_, cl_, false, std::numeric_limits<float>::infinity()};
  }

 private:
  Vec3f cl_, direction_;
};

class PointLight final : public LightShader {
 public:
  PointLight(const ShaderParams& p, const state::Matrix4& shaderToWorld)
      : cl_(p.triple("lightcolor", {1, 1, 1}) * p.number("intensity", 1)),
        from_(transformPoint(shaderToWorld, p.triple("from", {0, 0, 0}))) {}
  LightSample illuminate(Vec3f P) const override {
    Vec3f L = P - from_;
    float d2 = dot(L, L);
    return {L, d2 > 0 ? cl_ / d2 : Vec3f{}, false, std::sqrt(d2)};
  }

 private:
  Vec3f cl_, from_;
};

class SpotLight final : public LightShader {
 public:
  SpotLight(const ShaderParams& p, const state::Matrix4& shaderToWorld)
      : cl_(p.triple("lightcolor", {1, 1, 1}) * p.number("intensity", 1)),
        from_(transformPoint(shaderToWorld, p.triple("from", {0, 0, 0}))),
        axis_(normalize(transformPoint(shaderToWorld, p.triple("to", {0, 0, 1})) - from_)),
        cosOuter_(std::cos(p.number("coneangle", std::numbers::pi_v<float> / 6))),
        cosInner_(std::cos(p.number("coneangle", std::numbers::pi_v<float> / 6) -
                           p.number("conedeltaangle", std::numbers::pi_v<float> / 36))),
        beam_(p.number("beamdistribution", 2)) {}
  LightSample illuminate(Vec3f P) const override {
    Vec3f L = P - from_;
    float d2 = dot(L, L);
    if (!(d2 > 0)) return {L, {}, false, 0};
    float d = std::sqrt(d2);
    float cosAngle = dot(L, axis_) / d;
    float falloff = std::pow(std::fmax(cosAngle, 0.f), beam_) * smoothstep(cosOuter_, cosInner_, cosAngle);
    return {L, cl_ * (falloff / d2), false, d};
  }

 private:
  Vec3f cl_, from_, axis_;
  float cosOuter_, cosInner_, beam_;
};

}  // namespace

std::unique_ptr<LightShader> makeLightShader(const state::Light& light) {
  ShaderParams p(light.shader.params);
  const state::Matrix4& toWorld = light.lightToWorld.first();
  const std::string& name = light.shader.name;
  if (name == "ambientlight") return std::make_unique<AmbientLight>(p);
  if (name == "distantlight") return std::make_unique<DistantLight>(p, toWorld);
  if (name == "pointlight") return std::make_unique<PointLight>(p, toWorld);
  if (name == "spotlight") return std::make_unique<SpotLight>(p, toWorld);
  return nullptr;
}

}  // namespace ribfarm::render
