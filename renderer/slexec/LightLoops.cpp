// The light loops over a batch. illuminance runs its body once per light, for the points that
// light reaches inside the loop's cone, with L (surface to light) and Cl set as the renderer's
// light loop gives them (shadows, broad solar lights, categories: Illuminance.h).
// illuminate and solar, in light shaders, set L and say how each point is lit.
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "renderer/shading/Illuminance.h"
#include "renderer/shading/MarchLight.h"
#include "renderer/slexec/Exec.h"
#include "renderer/slexec/Operations.h"

namespace ribfarm::slexec {

void lightPoints(Exec& x, int P, Mask m) {
  std::array<ShadingContext*, kMaxBatch> contexts;
  std::array<Vec3f, kMaxBatch> positions;
  std::array<std::vector<shading::LightSample>*, kMaxBatch> into;
  std::array<int, kMaxBatch> lanes;
  size_t n = 0;
  const Operand position = x.operand(P);
  forEachLane(m, [&](int lane) {
    const Vec3f at = position.v(lane);
    const Mask bit = Mask{1} << lane;
    const size_t l = size_t(lane);
    if (x.lit & bit) {
      if (x.litAt[l] == at) return;
      if (x.lightsReusable & bit) {
        if (!(x.tubeKnown & bit)) {
          x.litAround[l] = shading::reuseTube(x.ctx(lane).frame(), x.evaluatedAt[l], x.lights[l]);
          x.tubeKnown |= bit;
        }
        if (x.litAround[l].radius > 0 && x.litAround[l].holds(at)) {
          x.litAt[l] = at;
          return;
        }
      }
    }
    contexts[n] = &x.ctx(lane);
    positions[n] = at;
    into[n] = &x.lights[l];
    lanes[n] = lane;
    x.litAt[l] = x.evaluatedAt[l] = at;
    x.lit |= bit;
    x.tubeKnown &= ~bit;
    ++n;
  });
  if (!n) return;
  ShadingContext::lightsOfBatch(std::span(contexts.data(), n), std::span(positions.data(), n), std::span(into.data(), n));
  for (size_t i = 0; i < n; ++i) {
    const Mask bit = Mask{1} << lanes[i];
    if (shading::lightsSameEverywhere(contexts[i]->object())) x.lightsReusable |= bit;
    else x.lightsReusable &= ~bit;
  }
}

namespace ops {
namespace {

void runIlluminance(Exec& x, const Instruction& in, Mask m) {
  const size_t first = size_t(in.aux);
  const std::string category = first ? x.str(in.args[0]) : std::string();
  const int P = in.args[first];
  const bool cone = in.args.size() - first == 3;
  const GlobalSlots& gs = x.program->globals;
  lightPoints(x, P, m);
  // Each point's lights, copied when the body asks for lights itself (at other positions).
  const bool copied = in.constant != 0;
  while (copied && x.loopLights.size() <= size_t(x.loopDepth)) x.loopLights.emplace_back();
  auto& lights = copied ? x.loopLights[size_t(x.loopDepth)] : x.lights;
  struct Nesting {
    int& depth;
    explicit Nesting(int& d) : depth(++d) {}
    ~Nesting() { --depth; }
  } nesting(x.loopDepth);
  size_t most = 0;
  forEachLane(m, [&](int lane) {
    if (copied) lights[size_t(lane)] = x.lights[size_t(lane)];
    most = std::max(most, lights[size_t(lane)].size());
  });
  const Operand toLight = x.operand(gs.L), color = x.operand(gs.Cl);
  const std::optional<Operand> opacity = gs.Ol >= 0 ? std::optional(x.operand(gs.Ol)) : std::nullopt;
  // L, Cl and Ol for the body, from the light as it reaches the point (a reference: copying the
  // sample to pick it stalls every point on its stores).
  const auto expose = [&](int lane, const shading::LightSample& seen) {
    toLight.setV(lane, std::isfinite(seen.distance) && seen.distance > 0 ? seen.L * seen.distance : seen.L);
    color.setV(lane, seen.Cl);
    if (opacity) opacity->setV(lane, seen.Ol);
  };
  for (size_t k = 0; k < most; ++k) {
    Mask active = 0;
    forEachLane(m, [&](int lane) {
      const std::vector<shading::LightSample>& all = lights[size_t(lane)];
      if (k >= all.size()) return;
      const shading::LightSample& s = all[k];
      if (s.ambient || !s.light || !shading::inCategory(*s.light, category)) return;
      Vec3f L = s.L;
      if (cone) {
        Vec3f axis = core::normalize(x.v(in.args[first + 1], lane));
        float angle = x.f(in.args[first + 2], lane);
        if (s.spread > 0) L = shading::nearestInCone(s.L, s.spread, axis);
        if (angle < std::numbers::pi_v<float> && dot(L, axis) < std::cos(angle)) return;
      }
      if (s.spread > 0) expose(lane, x.ctx(lane).along(x.v(P, lane), s, L));
      else expose(lane, s);
      active |= Mask{1} << lane;
    });
    if (active) runBlock(x, in.blocks[0], active);
  }
}

void runIlluminate(Exec& x, const Instruction& in, Mask m) {
  const GlobalSlots& gs = x.program->globals;
  const bool cone = in.args.size() == 3;
  // A cone is most often the same at every point (a spotlight's parameters): its axis and
  // cosine are then computed once.
  struct Cone {
    Vec3f axis;
    float angle = 0, cosine = 0;
  };
  const auto coneAt = [&](int lane) {
    const float angle = x.f(in.args[2], lane);
    return Cone{core::normalize(x.v(in.args[1], lane)), angle, std::cos(angle)};
  };
  const bool uniformCone = cone && !x.slot(in.args[1]).varying && !x.slot(in.args[2]).varying;
  const Cone shared = uniformCone ? coneAt(firstLane(m)) : Cone{};
  Mask lit = 0;
  const Operand Ps = x.operand(gs.Ps), from = x.operand(in.args[0]), toLight = x.operand(gs.L);
  forEachLane(m, [&](int lane) {
    Vec3f L = Ps.v(lane) - from.v(lane);
    toLight.setV(lane, L);
    x.emission[size_t(lane)] = shading::Emission::None;
    if (cone) {
      const Cone c = uniformCone ? shared : coneAt(lane);
      if (c.angle < std::numbers::pi_v<float> && dot(core::normalize(L), c.axis) < c.cosine) return;
    }
    x.emission[size_t(lane)] = shading::Emission::FromPoint;
    lit |= Mask{1} << lane;
  });
  if (lit) runBlock(x, in.blocks[0], lit);
}

// solar(axis, angle): light travelling along axis, through every direction within `angle` of it
// (PRMan's broad solar light). A cone of PI or more is read as BMRT read it, light along the
// axis alone: the thesis sun (luzdia) is solar(sol, PI), and lit every surface head on under
// the broad reading (docs/shaders/README.md).
void runSolar(Exec& x, const Instruction& in, Mask m) {
  const GlobalSlots& gs = x.program->globals;
  forEachLane(m, [&](int lane) {
    x.setV(gs.L, lane, core::normalize(x.v(in.args[0], lane)));
    x.emission[size_t(lane)] = shading::Emission::Solar;
    const float angle = x.f(in.args[1], lane);
    x.emissionAngle[size_t(lane)] = angle > 0 && angle < std::numbers::pi_v<float> * (1 - 1e-6f) ? angle : 0.f;
  });
  runBlock(x, in.blocks[0], m);
}

}  // namespace

Operation illuminance() { return runIlluminance; }
Operation illuminate() { return runIlluminate; }
Operation solar() { return runSolar; }

}  // namespace ops
}  // namespace ribfarm::slexec
