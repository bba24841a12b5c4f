#include "ShadingContext.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>


namespace ribfarm::shading {
namespace {

constexpr int kCachedLevels = 16;  // trace() depth with a light cache of its own (deeper ones share the last)

// The lights evaluated at one point, per ray level, reused by every context of a thread.
struct LightCache {
  uint64_t generation = 0;  // of the context that filled it
  const ObjectShading* object = nullptr;
  Vec3f P;
  bool valid = false;
  std::vector<LightSample> samples;
  ShadingGlobals globals;  // what the light shaders are called with, kept to spare its clearing
};

thread_local std::array<LightCache, kCachedLevels> caches;
thread_local uint64_t generations = 0;


}  // namespace

uint64_t ShadingContext::nextGeneration() { return ++generations; }

std::optional<Space> ShadingContext::space(std::string_view name, const Space& shader) const {
  static const Space world;
  if (name == "camera") return frame_.camera();
  return frame_.spaces().find(name, object_ ? object_->object : world, shader);
}

float ShadingContext::random() {
  if (!random_) random_.emplace(key_, kRandomStream);
  return random_->next();
}

Vec3f ShadingContext::trace(Vec3f P, Vec3f R) {
  if (level_ >= frame_.maxRayLevel()) return {};
  const ObjectShading* saved = object_;
  Vec3f savedNg = Ng_;
  ++level_;
  Vec3f c = tracer_.trace(*this, P, render::normalize(R));
  --level_;
  setObject(saved, savedNg);
  return c;
}

Vec3f ShadingContext::shadowed(const BoundLight& light, Vec3f P, Vec3f L, float distance, Vec3f Cl) {
  if (!light.shadows || !(Cl.x > 0 || Cl.y > 0 || Cl.z > 0)) return Cl;
  const ObjectShading* here = object_;
  Vec3f savedNg = Ng_;
  Vec3f through = Cl * tracer_.transmission(*this, P, L, distance);
  setObject(here, savedNg);  // a "shade" caster ran its own shader
  return through;
}

LightSample ShadingContext::along(Vec3f P, const LightSample& broad, Vec3f L) {
  if (!broad.traced || !(broad.tracedL == L)) {
    broad.tracedCl = shadowed(*broad.light, P, L, broad.distance, broad.Cl);
    broad.tracedL = L;
    broad.traced = true;
  }
  LightSample s = broad;
  s.L = L;
  s.Cl = broad.tracedCl;
  s.spread = 0;
  return s;
}

std::span<const LightSample> ShadingContext::lights(Vec3f P) {
  if (!object_ || forShadow_ || object_->lights.empty()) return {};
  LightCache& cache = caches[size_t(std::min(level_, kCachedLevels - 1))];
  if (cache.valid && cache.generation == generation_ && cache.object == object_ && cache.P == P) return cache.samples;
  cache.valid = false;
  cache.samples.clear();
  const ObjectShading* here = object_;
  ShadingGlobals& g = cache.globals;
  g.Ps = P;
  g.time = time_;
  for (const BoundLight* light : here->lights) {
    int n = light->emitter ? light->samples : 1;
    for (int k = 0; k < n; ++k) {
      g.L = g.Cl = g.Ol = {};
      float weight = 1;
      if (light->emitter) {
        if (!areaSamples_) areaSamples_.emplace(key_, kAreaLightStream);
        float u1 = areaSamples_->next();
        light->emitter->sample(u1, areaSamples_->next(), g.P, g.N);
        weight = light->emitter->area() / float(n);
      }
      Emission e = light->shader->illuminate(g, *this);
      if (e.kind == Emission::None) continue;
      LightSample s;
      s.Cl = g.Cl * weight;
      s.Ol = g.Ol;
      s.light = light;
      if (e.kind == Emission::Ambient) {
        s.ambient = true;
      } else {
        float length = render::length(g.L);
        if (!(length > 0)) continue;
        s.L = -g.L / length;
        s.distance = e.kind == Emission::Solar ? std::numeric_limits<float>::infinity() : length;
        // A broad solar light's shadow waits for the direction an illuminance loop picks.
        if (e.kind == Emission::Solar && e.angle > 0)
          s.spread = std::min(e.angle, std::numbers::pi_v<float>);
        else
          s.Cl = shadowed(*light, P, s.L, s.distance, s.Cl);
      }
      cache.samples.push_back(s);
    }
  }
  // The cache of this level may have been reused by a deeper trace inside a light: refill.
  cache.generation = generation_;
  cache.object = here;
  cache.P = P;
  cache.valid = true;
  return cache.samples;
}

}  // namespace ribfarm::shading
