#include "renderer/shading/ShadingContext.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <vector>

#include "renderer/shading/IrradianceGradients.h"

namespace ribfarm::shading {
namespace {

constexpr int kCachedLevels = 16;
constexpr int kDefaultGatherSamples = 16;
// A record's radius is at least this many pixels: finer detail than that is not cached.
constexpr float kSmallestRecordPixels = 1.5f;
constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr size_t kMostLitTogether = 64;  // points lightsOfBatch groups at once (a mask's bits)  // trace() depth with a light cache of its own (deeper ones share the last)

// The lights evaluated at one point, per ray level, reused by every context of a thread.
struct LightCache {
  uint64_t generation = 0;  // of the context that filled it
  const ObjectShading* object = nullptr;
  Vec3f P;
  bool valid = false;
  std::vector<LightSample> samples;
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
  Vec3f savedNg = Ng_, savedI = I_;
  ++level_;
  Vec3f c = tracer_.trace(*this, P, core::normalize(R));
  --level_;
  setObject(saved, savedNg);
  I_ = savedI;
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

Vec3f ShadingContext::transmission(Vec3f from, Vec3f to) {
  const Vec3f d = to - from;
  const float distance = core::length(d);
  if (!(distance > 0) || !std::isfinite(distance)) return {1, 1, 1};
  const ObjectShading* here = object_;
  Vec3f savedNg = Ng_;
  Vec3f through = tracer_.transmission(*this, from, d / distance, distance);
  setObject(here, savedNg);  // a "shade" caster ran its own shader
  return through;
}

template <class Draw, class F>
void ShadingContext::hemisphere(Vec3f n, int samples, Draw&& draw, F&& f) {
  const HemisphereFrame frame = hemisphereFrame(n);
  for (int k = 0; k < samples; ++k) {
    const auto [u1, u2] = draw(k);
    const float r = std::sqrt(u1), phi = 2 * std::numbers::pi_v<float> * u2;
    f(core::normalize(frame.t * (r * std::cos(phi)) + frame.s * (r * std::sin(phi)) + n * std::sqrt(std::max(0.f, 1 - u1))));
  }
}

int ShadingContext::gatherSamples(int samples) const {
  if (samples > 0) return samples;
  return object_ && object_->gather.samples > 0 ? object_->gather.samples : kDefaultGatherSamples;
}

float ShadingContext::gatherError(float maxError) const {
  if (maxError >= 0) return maxError;
  return object_ ? object_->gather.maxError : 0;
}

float ShadingContext::hiddenAlong(Vec3f P, Vec3f dir, float maxDistance) {
  const ObjectShading* here = object_;
  const Vec3f savedNg = Ng_;
  const Vec3f through = tracer_.transmission(*this, P, dir, maxDistance);
  setObject(here, savedNg);  // a "shade" caster ran its own shader
  return 1 - (through.x + through.y + through.z) / 3;
}

IrradianceRecord ShadingContext::gatherRecord(Vec3f P, Vec3f n, int samples, bool occlusion, float maxDistance) {
  // The directions depend on the point, its normal and the ray count alone: a record is the
  // same whoever computes it, and gathers of different counts at a point draw apart.
  auto bits = [](float v) { return uint64_t(std::bit_cast<uint32_t>(v)); };
  const uint64_t seed = core::mix64(core::mix64(core::mix64(bits(P.x) << 32 | bits(P.y)) ^ (bits(P.z) << 32 | bits(n.x))) ^
                                    (bits(n.y) << 32 | bits(n.z)) ^ (uint64_t(uint32_t(samples)) << 1 | (occlusion ? 1 : 0)));
  // Stratified over a side x side grid of the unit square (u1 = sin^2 theta picks the ring,
  // u2 the wedge of phi: the cells of IrradianceGradients), the rest uniform.
  const int side = int(std::sqrt(float(samples)));
  const uint32_t strata = uint32_t(side * side);
  auto cellOf = [&](int k) { return core::permute(uint32_t(k), strata, seed); };
  auto draw = [&](int k) {
    const float a = core::sample1D(seed, 2 * uint32_t(k)), b = core::sample1D(seed, 2 * uint32_t(k) + 1);
    if (uint32_t(k) >= strata) return std::pair{a, b};
    const uint32_t cell = cellOf(k);
    return std::pair{(float(cell % uint32_t(side)) + a) / float(side), (float(cell / uint32_t(side)) + b) / float(side)};
  };
  const ObjectShading* here = object_;
  const Vec3f savedNg = Ng_;
  const GatherSettings settings = here ? here->gather : GatherSettings{};
  std::vector<CellSample> cells(strata);
  Vec3f sum;
  double inverseDistances = 0;
  int k = 0;
  ++diffuseDepth_;
  hemisphere(n, samples, draw, [&](Vec3f dir) {
    const float d = tracer_.hitDistance(*this, P, dir, maxDistance);
    setObject(here, savedNg);
    if (d > 0 && std::isfinite(d)) inverseDistances += 1 / double(d);
    Vec3f seen;
    if (occlusion) {
      const float hidden = hiddenAlong(P, dir, maxDistance);
      seen = {hidden, hidden, hidden};
    } else {
      seen = trace(P, dir);
    }
    sum += seen;
    if (uint32_t(k) < strata) {
      const uint32_t cell = cellOf(k), ring = cell % uint32_t(side), wedge = cell / uint32_t(side);
      cells[ring * uint32_t(side) + wedge] = {seen, d};
    }
    ++k;
  });
  --diffuseDepth_;
  const float footprint = frame_.pixelFootprint(P);
  const float smallest = kSmallestRecordPixels * footprint, largest = std::max(smallest, settings.maxPixelDistance * footprint);
  const float harmonic = inverseDistances > 0 ? float(double(samples) / inverseDistances) : largest;
  IrradianceRecord r{P, n, sum / float(samples), std::clamp(harmonic, smallest, largest)};
  if (!std::isfinite(r.value.x + r.value.y + r.value.z)) return {P, n, {}, r.radius};
  // Hits nearer than the smallest record's radius count as that far: finer detail is not cached.
  r.gradients = irradianceGradients(hemisphereFrame(n), side, cells, smallest, r.radius);
  return r;
}

Vec3f ShadingContext::cached(const IrradianceCache& cache, std::vector<IrradianceRecord>* into, Vec3f P, Vec3f n,
                             int samples, float maxError, bool occlusion, float maxDistance) {
  if (auto v = cache.lookup(P, n, maxError, !object_ || object_->gather.gradients)) return *v;
  const IrradianceRecord r = gatherRecord(P, n, samples, occlusion, maxDistance);
  if (into) into->push_back(r);
  return r.value;
}

float ShadingContext::occlusion(Vec3f P, Vec3f N, int samples, float maxDistance, float maxError) {
  samples = gatherSamples(samples);
  const Vec3f n = core::normalize(N);
  if (!(dot(n, n) > 0) || !std::isfinite(P.x + P.y + P.z)) return 0;
  const float error = gatherError(maxError);
  if (error > 0 && level_ == 0 && frame_.gathersFromCache())  // gradients may carry a record past 1
    return std::min(1.f, cached(frame_.occlusionCache(), records_ ? &records_->occlusion : nullptr, P, n, samples, error, true,
                                maxDistance).x);
  float hidden = 0;
  hemisphere(n, samples, [&](int) { return std::pair{random(), random()}; },
             [&](Vec3f dir) { hidden += hiddenAlong(P, dir, maxDistance); });
  return hidden / float(samples);
}

Vec3f ShadingContext::indirectDiffuse(Vec3f P, Vec3f N, int samples, float maxError) {
  samples = gatherSamples(samples);
  const Vec3f n = core::normalize(N);
  const int deepest = object_ ? object_->gather.maxDiffuseDepth : GatherSettings{}.maxDiffuseDepth;
  if (!(dot(n, n) > 0) || !std::isfinite(P.x + P.y + P.z) || diffuseDepth_ >= deepest) return {};
  const float error = gatherError(maxError);
  if (error > 0 && level_ == 0 && frame_.gathersFromCache())
    return cached(frame_.irradianceCache(), records_ ? &records_->irradiance : nullptr, P, n, samples, error, false, kInfinity);
  Vec3f sum;
  ++diffuseDepth_;
  hemisphere(n, samples, [&](int) { return std::pair{random(), random()}; }, [&](Vec3f dir) { sum += trace(P, dir); });
  --diffuseDepth_;
  return sum / float(samples);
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
  const ObjectShading* here = object_;
  ShadingContext* self = this;
  std::vector<LightSample>* into = &cache.samples;
  lightsOfBatch(std::span(&self, 1), std::span(&P, 1), std::span(&into, 1));
  // The cache of this level may have been reused by a deeper trace inside a light: refill.
  cache.generation = generation_;
  cache.object = here;
  cache.P = P;
  cache.valid = true;
  return cache.samples;
}

void ShadingContext::lightsOfBatch(std::span<ShadingContext* const> contexts, std::span<const Vec3f> P,
                                   std::span<std::vector<LightSample>* const> out) {
  // Points are grouped by object (its lights), in the order of their first point.
  for (size_t first = 0; first < contexts.size(); first += kMostLitTogether) {
    const size_t n = std::min(kMostLitTogether, contexts.size() - first);
    uint64_t grouped = 0;
    for (size_t i = 0; i < n; ++i) {
      out[first + i]->clear();
      const ShadingContext& c = *contexts[first + i];
      if (!c.object_ || c.forShadow_ || c.object_->lights.empty()) grouped |= uint64_t{1} << i;
    }
    std::array<size_t, kMostLitTogether> lanes;
    for (size_t i = 0; i < n; ++i) {
      if (grouped >> i & 1) continue;
      size_t count = 0;
      for (size_t j = i; j < n; ++j)
        if (!(grouped >> j & 1) && contexts[first + j]->object_ == contexts[first + i]->object_) {
          lanes[count++] = first + j;
          grouped |= uint64_t{1} << j;
        }
      lightsOfObject(contexts, P, out, std::span(lanes.data(), count));
    }
  }
}

void ShadingContext::lightsOfObject(std::span<ShadingContext* const> contexts, std::span<const Vec3f> P,
                                    std::span<std::vector<LightSample>* const> out, std::span<const size_t> lanes) {
  // What the light shaders are called with, one set per nesting (a light may trace, and the
  // shaders hit run light loops of their own), kept to spare their clearing.
  struct Scratch {
    std::vector<ShadingGlobals> globals;
    std::vector<ShadingGlobals*> points;
    std::vector<ShadingContext*> contexts;
    std::vector<Emission> emissions;
    std::vector<float> areaDraws;  // per point, its area lights' sample numbers in order
  };
  thread_local std::deque<Scratch> scratches;  // references stay valid as it grows
  thread_local size_t depth = 0;
  if (scratches.size() == depth) scratches.emplace_back();
  Scratch& w = scratches[depth];
  struct Nesting {
    size_t& depth;
    explicit Nesting(size_t& d) : depth(++d) {}
    ~Nesting() { --depth; }
  } nesting(depth);
  const ObjectShading* here = contexts[lanes[0]]->object_;
  const size_t n = lanes.size();
  w.globals.resize(n);
  w.points.resize(n);
  w.contexts.resize(n);
  w.emissions.resize(n);
  size_t draws = 0;  // area light numbers a point draws
  for (const BoundLight* light : here->lights)
    if (light->emitter) draws += 2 * size_t(light->samples);
  // Each point draws its area lights' numbers in the order one point at a time would.
  w.areaDraws.resize(n * draws);
  for (size_t j = 0; j < n; ++j) {
    ShadingContext& c = *contexts[lanes[j]];
    w.points[j] = &w.globals[j];
    w.contexts[j] = &c;
    w.globals[j].Ps = P[lanes[j]];
    w.globals[j].time = c.time_;
    if (draws && !c.areaSamples_) c.areaSamples_.emplace(c.key_, kAreaLightStream);
    for (size_t d = 0; d < draws; ++d) w.areaDraws[j * draws + d] = c.areaSamples_->next();
  }
  size_t drawn = 0;
  for (const BoundLight* light : here->lights) {
    const int samples = light->emitter ? light->samples : 1;
    for (int k = 0; k < samples; ++k, drawn += light->emitter ? 2 : 0) {
      float weight = 1;
      for (size_t j = 0; j < n; ++j) {
        ShadingGlobals& g = w.globals[j];
        g.L = g.Cl = g.Ol = {};
        if (!light->emitter) {  // a light of no surface of its own sees the lit surface's (as Pixie's lights do)
          g.P = P[lanes[j]];
          g.N = g.Ng = w.contexts[j]->Ng_;
          g.I = w.contexts[j]->I_;
        } else {
          light->emitter->sample(w.areaDraws[j * draws + drawn], w.areaDraws[j * draws + drawn + 1], g.P, g.N);
          weight = light->sampleWeight;
        }
      }
      // A light the same at every point runs for the first and is copied to the others.
      const size_t runs = light->shader->sameAtEveryPoint() && !light->emitter ? 1 : n;
      light->shader->illuminateBatch(std::span(w.points.data(), runs), std::span(w.contexts.data(), runs),
                                     std::span(w.emissions.data(), runs));
      for (size_t j = runs; j < n; ++j) {
        w.globals[j].L = w.globals[0].L;
        w.globals[j].Cl = w.globals[0].Cl;
        w.globals[j].Ol = w.globals[0].Ol;
        w.emissions[j] = w.emissions[0];
      }
      for (size_t j = 0; j < n; ++j) {
        const Emission e = w.emissions[j];
        if (e.kind == Emission::None) continue;
        const ShadingGlobals& g = w.globals[j];
        LightSample s;
        s.Cl = g.Cl * weight;
        s.Ol = g.Ol;
        s.light = light;
        if (e.kind == Emission::Ambient) {
          s.ambient = true;
        } else {
          float length = core::length(g.L);
          if (!(length > 0)) continue;
          s.L = -g.L / length;
          s.distance = e.kind == Emission::Solar ? std::numeric_limits<float>::infinity() : length;
          // A broad solar light's shadow waits for the direction an illuminance loop picks.
          if (e.kind == Emission::Solar && e.angle > 0)
            s.spread = std::min(e.angle, std::numbers::pi_v<float>);
          else
            s.Cl = w.contexts[j]->shadowed(*light, P[lanes[j]], s.L, s.distance, s.Cl);
        }
        out[lanes[j]]->push_back(s);
      }
    }
  }
}

}  // namespace ribfarm::shading
