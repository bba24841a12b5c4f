#include "SurfaceShader.h"

#include <cmath>

#include "ShaderParams.h"

namespace ribfarm::render {
namespace {

Vec3f faceforward(Vec3f N, Vec3f I) { return dot(N, I) > 0 ? -N : N; }

// The light loops of the shading language's ambient(), diffuse() and specular().
Vec3f ambient(const ShadingGlobals& g) {
  Vec3f c;
  for (const LightSample& s : g.lights) {
    if (s.ambient) c += s.Cl;
  }
  return c;
}

Vec3f diffuse(const ShadingGlobals& g, Vec3f Nf) {
  Vec3f c;
  for (const LightSample& s : g.lights) {
    if (s.ambient) continue;
    float cosine = dot(Nf, normalize(-s.L));
    if (cosine > 0) c += s.Cl * cosine;
  }
  return c;
}

Vec3f specular(const ShadingGlobals& g, Vec3f Nf, Vec3f V, float roughness) {
  Vec3f c;
  float exponent = roughness > 0 ? 1 / roughness : 1e6f;
  for (const LightSample& s : g.lights) {
    if (s.ambient) continue;
    Vec3f Ln = normalize(-s.L);
    if (dot(Nf, Ln) <= 0) continue;
    float nh = dot(Nf, normalize(Ln + V));
    if (nh > 0) c += s.Cl * std::pow(nh, exponent);
  }
  return c;
}

class ConstantSurface final : public SurfaceShader {
 public:
  void shade(const ShadingGlobals& g, Vec3f& Ci, Vec3f& Oi) const override {
    Oi = g.Os;
    Ci = g.Os * g.Cs;
  }
};

// RenderMan's default when no Surface is given: a facing ratio, so shapes read without lights.
class DefaultSurface final : public SurfaceShader {
 public:
  void shade(const ShadingGlobals& g, Vec3f& Ci, Vec3f& Oi) const override {
    float d = std::fabs(dot(g.N, g.I));
    Oi = g.Os;
    Ci = g.Os * g.Cs * (0.2f + 0.8f * d);
  }
};

class MatteSurface final : public SurfaceShader {
 public:
  explicit MatteSurface(const ShaderParams& p) : Ka_(p.number("Ka", 1)), Kd_(p.number("Kd", 1)) {}
  void shade(const ShadingGlobals& g, Vec3f& Ci, Vec3f& Oi) const override {
    Vec3f Nf = faceforward(g.N, g.I);
    Oi = g.Os;
    Ci = g.Os * g.Cs * (Ka_ * ambient(g) + Kd_ * diffuse(g, Nf));
  }

 private:
  float Ka_, Kd_;
};

class PlasticSurface final : public SurfaceShader {
 public:
  explicit PlasticSurface(const ShaderParams& p)
      : Ka_(p.number("Ka", 1)), Kd_(p.number("Kd", 0.5f)), Ks_(p.number("Ks", 0.5f)),
        roughness_(p.number("roughness", 0.1f)), specularColor_(p.triple("specularcolor", {1, 1, 1})) {}
  void shade(const ShadingGlobals& g, Vec3f& Ci, Vec3f& Oi) const override {
    Vec3f Nf = faceforward(g.N, g.I);
    Oi = g.Os;
    Ci = g.Os * (g.Cs * (Ka_ * ambient(g) + Kd_ * diffuse(g, Nf)) +
                 specularColor_ * Ks_ * specular(g, Nf, -g.I, roughness_));
  }

 private:
  float Ka_, Kd_, Ks_, roughness_;
  Vec3f specularColor_;
};

}  // namespace

std::unique_ptr<SurfaceShader> makeSurfaceShader(const state::ShaderBinding& binding) {
  ShaderParams p(binding.params);
  if (!binding.bound() || binding.name == "defaultsurface") return std::make_unique<DefaultSurface>();
  if (binding.name == "constant") return std::make_unique<ConstantSurface>();
  if (binding.name == "matte") return std::make_unique<MatteSurface>(p);
  if (binding.name == "plastic") return std::make_unique<PlasticSurface>(p);
  return nullptr;
}

}  // namespace ribfarm::render
