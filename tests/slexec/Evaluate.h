#pragma once
// Runs a shading-language shader's body over a few points without a renderer: for the
// builtins and the control flow that need no lights, textures or spaces. Each point's globals
// are given; the result is each point's value of a named variable.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "renderer/slexec/Exec.h"
#include "renderer/slexec/LoadedShader.h"

namespace ribfarm::slexec::testing {

struct Evaluation {
  std::shared_ptr<const LoadedShader> shader;
  std::string errors;
  std::unique_ptr<Exec> x;
  std::vector<ShadingGlobals> points;
  InstanceData instance;

  int slotNamed(const std::string& name) const {
    for (size_t i = 0; i < shader->program->slots.size(); ++i)
      if (shader->program->slots[i].name == name) return int(i);
    return -1;
  }
  float f(const std::string& name, int lane = 0) { return x->f(slotNamed(name), lane); }
  Vec3f v(const std::string& name, int lane = 0) { return x->v(slotNamed(name), lane); }
};

// Compiles `source` (a surface shader) and runs it over `points` (s, t, u, v, P, N ... as
// given), lanes = points; parameters take their defaults.
inline Evaluation evaluate(const std::string& source, std::vector<ShadingGlobals> points = {ShadingGlobals{}}) {
  Evaluation e;
  e.shader = loadShader("test.sl", source, e.errors);
  if (!e.shader) return e;
  const Program& p = *e.shader->program;
  e.points = std::move(points);
  e.x = std::make_unique<Exec>(p);
  Exec& x = *e.x;
  x.instance = &e.instance;
  x.n = int(e.points.size());
  const GlobalSlots& g = p.globals;
  for (int lane = 0; lane < x.n; ++lane) {
    ShadingGlobals& pt = e.points[size_t(lane)];
    x.globals[size_t(lane)] = &pt;
    auto setF = [&](int slot, float value) {
      if (slot >= 0) x.setF(slot, lane, value);
    };
    auto setV = [&](int slot, Vec3f value) {
      if (slot >= 0) x.setV(slot, lane, value);
    };
    setF(g.s, pt.s), setF(g.t, pt.t), setF(g.u, pt.u), setF(g.v, pt.v), setF(g.du, pt.du), setF(g.dv, pt.dv);
    setV(g.P, pt.P), setV(g.N, pt.N), setV(g.Ng, pt.Ng), setV(g.I, pt.I), setV(g.Cs, pt.Cs), setV(g.Os, pt.Os);
    setV(g.dPdu, pt.dPdu), setV(g.dPdv, pt.dPdv);
  }
  const Mask all = x.n >= 64 ? ~Mask{0} : (Mask{1} << x.n) - 1;
  x.frames.assign(1, {true});
  for (const ParameterSlot& ps : p.parameters) runBlock(x, ps.initialize, all);
  runBlock(x, p.body, all);
  return e;
}

}  // namespace ribfarm::slexec::testing
