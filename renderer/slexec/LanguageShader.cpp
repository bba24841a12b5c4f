#include "renderer/slexec/LanguageShader.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>

#include "renderer/slexec/BuiltinOperations.h"
#include "renderer/slexec/Exec.h"
#include "renderer/slexec/Operations.h"

namespace ribfarm::slexec {
namespace {

std::atomic<bool> confinedToTheJob{false};

bool insideTheJob(const std::string& name) {
  const std::filesystem::path p(name);
  if (p.is_absolute()) return false;
  for (const auto& part : p)
    if (part == "..") return false;
  return true;
}

using shading::ShaderKind;
using slcomp::ShaderType;

ShaderType typeFor(ShaderKind k) {
  switch (k) {
    case ShaderKind::Surface: return ShaderType::Surface;
    case ShaderKind::Displacement: return ShaderType::Displacement;
    case ShaderKind::Light: return ShaderType::Light;
    case ShaderKind::Volume: return ShaderType::Volume;
    case ShaderKind::Imager: return ShaderType::Imager;
  }
  return ShaderType::Surface;
}

// The Execs of one thread, by program: a stack per program, as a shader's trace() may shade
// another point with the same program before this one finishes.
class ExecPool {
 public:
  static Exec& acquire(const LoadedShader& s) {
    Stack& stack = stackOf(s.serial);
    if (stack.inUse == stack.execs.size()) {
      stack.execs.push_back(std::make_unique<Exec>(*s.program));
    }
    return *stack.execs[stack.inUse++];
  }
  static void release(const LoadedShader& s) { --stackOf(s.serial).inUse; }

 private:
  struct Stack {
    std::vector<std::unique_ptr<Exec>> execs;
    size_t inUse = 0;
  };
  // The last program's stack is kept at hand: a surface and its lights alternate, so two.
  static Stack& stackOf(uint64_t serial) {
    thread_local std::unordered_map<uint64_t, Stack> pool;
    thread_local std::pair<uint64_t, Stack*> recent[2] = {{0, nullptr}, {0, nullptr}};
    for (auto& r : recent)
      if (r.first == serial) return *r.second;
    Stack* stack = &pool[serial];  // node-based: the address stays as the map grows
    recent[1] = recent[0];
    recent[0] = {serial, stack};
    return *stack;
  }
};

struct Acquired {
  const LoadedShader& shader;
  Exec& x;
  explicit Acquired(const LoadedShader& s) : shader(s), x(ExecPool::acquire(s)) {}
  ~Acquired() { ExecPool::release(shader); }
};

Vec3f finiteOr(Vec3f v, Vec3f otherwise) { return finite(v) ? v : otherwise; }

// How a RIB parameter's declared type reads to the shader: the same basic type, or one RSL
// converts (points, vectors, normals and hpoints into one another; integers into floats).
bool compatible(const rib::Declaration& d, const slcomp::Type& t) {
  using VT = rib::ValueType;
  switch (t.basic) {
    case BasicType::Float: return d.type == VT::Float || d.type == VT::Integer;
    case BasicType::String: return d.type == VT::String;
    case BasicType::Color: return d.type == VT::Color;
    case BasicType::Point:
    case BasicType::Vector:
    case BasicType::Normal: return d.type == VT::Point || d.type == VT::Vector || d.type == VT::Normal || d.type == VT::HPoint;
    case BasicType::Matrix: return d.type == VT::Matrix;
    default: return false;
  }
}

// The shading point one derivative step along u (or v): the position moved along dPdu (or
// dPdv), and s and t with u and v (as they are without texture coordinates).
ShadingGlobals stepped(const ShadingGlobals& g, bool alongU) {
  ShadingGlobals n = g;
  const float step = (alongU ? g.du : g.dv) != 0 ? (alongU ? g.du : g.dv) : kDerivativeStep;
  if (alongU) {
    n.P = g.P + g.dPdu * step;
    n.u += step;
    n.s += step;
  } else {
    n.P = g.P + g.dPdv * step;
    n.v += step;
    n.t += step;
  }
  n.I = n.P - g.E;
  return n;
}

// The globals a program reads, as (slot, member) pairs: loading a point's globals walks only
// these.
struct GlobalLoads {
  std::vector<std::pair<int, Vec3f ShadingGlobals::*>> triples;
  std::vector<std::pair<int, float ShadingGlobals::*>> floats;
  std::vector<int> zeros;  // dPdtime, dtime: not tracked by the renderer

  explicit GlobalLoads(const GlobalSlots& s) {
    const std::pair<int, Vec3f ShadingGlobals::*> t[] = {
        {s.P, &ShadingGlobals::P},   {s.N, &ShadingGlobals::N},       {s.Ng, &ShadingGlobals::Ng},
        {s.I, &ShadingGlobals::I},   {s.E, &ShadingGlobals::E},       {s.dPdu, &ShadingGlobals::dPdu},
        {s.dPdv, &ShadingGlobals::dPdv}, {s.Cs, &ShadingGlobals::Cs}, {s.Os, &ShadingGlobals::Os},
        {s.Ps, &ShadingGlobals::Ps}, {s.L, &ShadingGlobals::L},       {s.Cl, &ShadingGlobals::Cl},
        {s.Ol, &ShadingGlobals::Ol}, {s.Ci, &ShadingGlobals::Ci},     {s.Oi, &ShadingGlobals::Oi}};
    const std::pair<int, float ShadingGlobals::*> f[] = {
        {s.s, &ShadingGlobals::s},   {s.t, &ShadingGlobals::t},   {s.u, &ShadingGlobals::u},       {s.v, &ShadingGlobals::v},
        {s.du, &ShadingGlobals::du}, {s.dv, &ShadingGlobals::dv}, {s.time, &ShadingGlobals::time},
        {s.alpha, &ShadingGlobals::alpha}};
    for (const auto& e : t)
      if (e.first >= 0) triples.push_back(e);
    for (const auto& e : f)
      if (e.first >= 0) floats.push_back(e);
    for (int z : {s.dPdtime, s.dtime})
      if (z >= 0) zeros.push_back(z);
  }

  // Into the first `lanes` points of `x`, from their globals.
  void load(Exec& x, int lanes) const {
    for (const auto& [slot, member] : triples) {
      const Operand into = x.operand(slot);
      for (int lane = 0; lane < lanes; ++lane) into.setV(lane, x.g(lane).*member);
    }
    for (const auto& [slot, member] : floats) {
      const Operand into = x.operand(slot);
      for (int lane = 0; lane < lanes; ++lane) into.setF(lane, x.g(lane).*member);
    }
    for (int slot : zeros)
      for (int lane = 0; lane < lanes; ++lane) std::fill_n(x.at(slot, lane), x.slot(slot).floats, 0.f);
  }
};

class Binding {
 public:
  Binding(std::shared_ptr<const LoadedShader> s, const shading::ShaderSource& source, const rib::DiagnosticSink& sink)
      : shader_(std::move(s)), loads_(shader_->program->globals) {
    const Program& p = *shader_->program;
    instance_.shaderSpace = {source.shaderToWorld, source.shaderToWorld.inverse().value_or(state::Matrix4())};
    instance_.messages = std::make_shared<ShaderMessages>(sink, source.where, std::string(source.request),
                                                          fmt::format("shader \"{}\" ({})", source.name, shader_->file));
    if (source.options)
      instance_.format = {float(source.options->xResolution), float(source.options->yResolution), source.options->pixelAspectRatio};
    bindDefaults(p);
    if (source.params) bindRequest(p, source, sink);
    openFiles(p.textureNames, instance_.textures, source, sink);
    openFiles(p.shadowNames, instance_.shadows, source, sink);
  }

  bool hasParameter(std::string_view name) const { return parameter(name) != nullptr; }
  const Program& program() const { return *shader_->program; }

  // The files the string slots `names` hold, each opened once into `files` (a missing or
  // unreadable one reports and looks up nothing).
  template <class Map>
  void openFiles(const std::vector<int>& names, std::map<std::string, std::unique_ptr<Map>, std::less<>>& files,
                 const shading::ShaderSource& source, const rib::DiagnosticSink& sink) {
    for (int slot : names) {
      const std::string& name = instance_.strings[size_t(shader_->program->slots[size_t(slot)].string)];
      // "raytrace" and "reflection" name no file: BMRT's shaders trace instead of looking up.
      if (name == "raytrace" || name == "reflection") continue;
      if (confinedToTheJob && !name.empty() && !insideTheJob(name)) {
        refuseOutside(sink, source, name);
        continue;
      }
      if (!name.empty() && !files.count(name)) files.emplace(name, std::make_unique<Map>(name, sink, source.where, source.name));
    }
  }

  void refuseOutside(const rib::DiagnosticSink& sink, const shading::ShaderSource& source, const std::string& name) {
    rib::report(sink, source.where, source.request, rib::ErrorCode::NoFile, rib::Severity::Error,
                fmt::format("shader \"{}\" ({}): texture \"{}\" is outside the job (absolute or with \"..\"); not read",
                            source.name, shader_->file, name));
  }

  // How many shading points one batch holds: a program that takes derivatives runs each
  // point as a group of three lanes (Derivatives.cpp): the point, and the point a step along
  // u and along v.
  int pointsPerBatch() const { return program().usesDerivatives ? kMaxBatch / 3 : kMaxBatch; }

  // Runs the program over `points`, each with its context, in batches of pointsPerBatch():
  // `prepare(g)` sets what a point's globals start as, `finish(x, slots, lane, g)` stores its
  // results (called for the points in order).
  template <class Prepare, class Finish>
  void run(std::span<ShadingGlobals* const> points, std::span<ShadingContext* const> contexts, Prepare&& prepare,
           Finish&& finish) const {
    const size_t batch = size_t(pointsPerBatch());
    for (size_t i = 0; i < points.size(); i += batch) {
      const size_t n = std::min(batch, points.size() - i);
      if (!uniformsDiffer(points.subspan(i, n))) {
        runBatch(points.subspan(i, n), contexts.subspan(i, n), prepare, finish);
        continue;
      }
      for (size_t k = i; k < i + n; ++k) runBatch(points.subspan(k, 1), contexts.subspan(k, 1), prepare, finish);
    }
  }

  // One point.
  template <class Prepare, class Finish>
  void run(ShadingGlobals& g, ShadingContext* ctx, Prepare&& prepare, Finish&& finish) const {
    ShadingGlobals* points[1] = {&g};
    ShadingContext* contexts[1] = {ctx};
    runBatch(std::span<ShadingGlobals* const>(points), std::span<ShadingContext* const>(contexts), prepare, finish);
  }

 private:
  // Whether primitive variables give a uniform parameter different values at two of the
  // points (a "varying float Kd" on a shader's uniform Kd, or two primitives' constants): the
  // program computes with a uniform once a batch, so such points run one at a time.
  bool uniformsDiffer(std::span<ShadingGlobals* const> points) const {
    const Program& p = *shader_->program;
    const auto& first = points[0]->variables;
    for (const ShadingGlobals* g : points)
      for (const geometry::HitVariable& var : g->variables) {
        const ParameterSlot* ps = parameter(*var.name);
        if (!ps || p.slots[size_t(ps->slot)].varying) continue;
        auto same = std::find_if(first.begin(), first.end(), [&](const geometry::HitVariable& v) { return *v.name == *var.name; });
        if (same == first.end() || same->values != var.values) return true;
      }
    return false;
  }

  template <class Prepare, class Finish>
  void runBatch(std::span<ShadingGlobals* const> points, std::span<ShadingContext* const> contexts, Prepare&& prepare,
                Finish&& finish) const {
    Acquired a(*shader_);
    Exec& x = a.x;
    const Program& p = *shader_->program;
    const int group = p.usesDerivatives ? 3 : 1;
    thread_local std::vector<ShadingGlobals> neighbours;
    if (group == 3) neighbours.resize(2 * points.size());
    x.n = int(points.size()) * group;
    for (size_t i = 0; i < points.size(); ++i) {
      ShadingGlobals& g = *points[i];
      prepare(g);
      const size_t lane = i * size_t(group);
      x.globals[lane] = &g;
      if (group == 3) {
        neighbours[2 * i] = stepped(g, true);
        neighbours[2 * i + 1] = stepped(g, false);
        x.globals[lane + 1] = &neighbours[2 * i];
        x.globals[lane + 2] = &neighbours[2 * i + 1];
      }
      for (size_t k = 0; k < size_t(group); ++k) x.contexts[lane + k] = contexts[i];
    }
    const Mask all = x.n >= kMaxBatch ? ~Mask{0} : (Mask{1} << x.n) - 1;
    x.instance = &instance_;
    std::copy(instance_.uniformArena.begin(), instance_.uniformArena.end(), x.arena.begin());
    if (x.stringsOf != &instance_ || p.writesStrings) {
      std::copy(instance_.strings.begin(), instance_.strings.end(), x.strings.begin());
      x.stringsOf = &instance_;
    }
    for (const auto& [slot, values] : instance_.varyingParameters) {
      const Operand into = x.operand(slot);
      for (int lane = 0; lane < x.n; ++lane) std::copy(values.begin(), values.end(), into.at(lane));
    }
    loads_.load(x, x.n);
    std::fill_n(x.emission.begin(), x.n, p.emits ? shading::Emission::None : shading::Emission::Ambient);
    std::fill_n(x.emissionAngle.begin(), x.n, 0.f);
    x.frames.assign(1, {true});
    x.lit = x.lightsReusable = x.tubeKnown = 0;
    for (size_t k : instance_.perBatchDefaults) runBlock(x, p.parameters[k].initialize, all);
    for (int lane = 0; lane < x.n; ++lane)
      if (!x.g(lane).variables.empty()) primitiveVariables(x, lane, lane % group == 0);
    runBlock(x, p.body, all);
    x.frames.clear();
    for (size_t i = 0; i < points.size(); ++i) finish(x, p.globals, int(i) * group, *points[i]);
  }

  // The primitive's variables of the parameters' names override them at this point (a
  // uniform parameter's from the shading point, not the neighbours that derivatives add).
  void primitiveVariables(Exec& x, int lane, bool shadingPoint) const {
    const Program& p = *shader_->program;
    for (const geometry::HitVariable& var : x.g(lane).variables) {
      const ParameterSlot* ps = parameter(*var.name);
      if (!ps || var.values.empty() || ps->info.type.basic == BasicType::String) continue;
      if (!shadingPoint && !p.slots[size_t(ps->slot)].varying) continue;
      const int floats = p.slots[size_t(ps->slot)].floats;
      float* into = x.at(ps->slot, lane);
      if (int(var.values.size()) >= floats) std::copy(var.values.begin(), var.values.begin() + floats, into);
      else if (var.values.size() == 1) std::fill(into, into + floats, var.values[0]);  // a grey colour
    }
  }

  const ParameterSlot* parameter(std::string_view name) const {
    for (const ParameterSlot& ps : shader_->program->parameters)
      if (ps.info.name == name) return &ps;
    return nullptr;
  }

  // The defaults that need no shading point, computed once in an Exec of their own.
  void bindDefaults(const Program& p) {
    Exec x(p);
    x.instance = &instance_;
    x.n = 1;
    ShadingGlobals none;
    x.globals[0] = &none;
    for (size_t k = 0; k < p.parameters.size(); ++k) {
      const ParameterSlot& ps = p.parameters[k];
      if (ps.defaultPerBatch) {
        instance_.perBatchDefaults.push_back(k);
        continue;
      }
      x.frames.assign(1, {true});
      runBlock(x, ps.initialize, 1);
    }
    instance_.uniformArena.assign(x.arena.begin(), x.arena.begin() + p.arenaFloatsUniform);
    instance_.strings = x.strings;
    for (const ParameterSlot& ps : p.parameters) {
      const Slot& s = p.slots[size_t(ps.slot)];
      if (s.varying && !ps.defaultPerBatch) instance_.varyingParameters.push_back({ps.slot, std::vector<float>(x.at(ps.slot, 0), x.at(ps.slot, 0) + s.floats)});
    }
  }

  void report(const rib::DiagnosticSink& sink, const shading::ShaderSource& source, rib::Severity severity, std::string message) {
    shading::detail::reportParam(sink, source, severity, std::move(message));
  }

  // The request's parameter list over the defaults: typed by the shader's declarations,
  // points, vectors and normals carried from the shader's space to "current" space.
  void bindRequest(const Program& p, const shading::ShaderSource& source, const rib::DiagnosticSink& sink) {
    for (const rib::Parameter& rp : *source.params) {
      const ParameterSlot* ps = parameter(rp.name);
      if (!ps) {
        report(sink, source, rib::Severity::Warning,
               fmt::format("shader \"{}\" ({}) has no parameter \"{}\"; ignored", source.name, shader_->file, rp.name));
        continue;
      }
      const slcomp::Type& type = ps->info.type;
      if (rp.declared && !compatible(rp.decl, type)) {
        report(sink, source, rib::Severity::Error,
               fmt::format("shader \"{}\" ({}) declares \"{}\" as {}, and the RIB gives a {}; the default is used", source.name,
                           shader_->file, rp.name, type.name(), rib::typeText(rp.decl)));
        continue;
      }
      const Slot& slot = p.slots[size_t(ps->slot)];
      if (type.basic == BasicType::String) {
        const rib::StringArray* strings = rp.strings();
        if (!strings || strings->empty()) {
          report(sink, source, rib::Severity::Warning,
                 fmt::format("shader \"{}\" parameter \"{}\" needs a string; ignored", source.name, rp.name));
          continue;
        }
        for (size_t i = 0; i < strings->size() && i < size_t(std::max(1, slot.arrayLength)); ++i)
          instance_.strings[size_t(slot.string) + i] = (*strings)[i];
        std::erase(instance_.perBatchDefaults, size_t(ps - p.parameters.data()));
        continue;
      }
      std::vector<float> values;
      if (rp.floats()) values.assign(rp.floats()->begin(), rp.floats()->end());
      if (rp.ints()) values.assign(rp.ints()->begin(), rp.ints()->end());
      if (values.size() == 1 && type.basic == BasicType::Color) values.assign(3, values[0]);  // a grey
      if (int(values.size()) < slot.floats) {
        report(sink, source, rib::Severity::Warning,
               fmt::format("shader \"{}\" parameter \"{}\" ({}) needs {} numbers, got {}; ignored", source.name, rp.name,
                           type.name(), slot.floats, values.size()));
        continue;
      }
      values.resize(size_t(slot.floats));
      if (std::any_of(values.begin(), values.end(), [](float v) { return !std::isfinite(v); })) {
        report(sink, source, rib::Severity::Error,
               fmt::format("shader \"{}\" parameter \"{}\" is not finite (NaN or infinity); the default is used", source.name, rp.name));
        continue;
      }
      toCurrentSpace(type.basic, values);
      std::erase(instance_.perBatchDefaults, size_t(ps - p.parameters.data()));
      if (slot.varying) {
        std::erase_if(instance_.varyingParameters, [&](const auto& v) { return v.first == ps->slot; });
        instance_.varyingParameters.push_back({ps->slot, values});
      } else {
        std::copy(values.begin(), values.end(), instance_.uniformArena.begin() + slot.offset);
      }
    }
  }

  void toCurrentSpace(BasicType b, std::vector<float>& values) const {
    const shading::Space& s = instance_.shaderSpace;
    for (size_t i = 0; i + 2 < values.size(); i += 3) {
      Vec3f v{values[i], values[i + 1], values[i + 2]};
      if (b == BasicType::Point) v = geometry::transformPoint(s.toWorld, v);
      else if (b == BasicType::Vector) v = geometry::transformVector(s.toWorld, v);
      else if (b == BasicType::Normal) v = geometry::transformNormal(s.fromWorld, v);
      else return;
      values[i] = v.x, values[i + 1] = v.y, values[i + 2] = v.z;
    }
  }

  std::shared_ptr<const LoadedShader> shader_;
  GlobalLoads loads_;
  InstanceData instance_;
};

geometry::SurfaceNeeds needsOf(const Program& p) {
  const GlobalSlots& s = p.globals;
  geometry::SurfaceNeeds n = geometry::kNeedsNg | geometry::kNeedsColors;
  if (s.P >= 0 || s.I >= 0 || s.E >= 0 || p.usesLights || p.usesRayTracing) n |= geometry::kNeedsPosition;
  if (s.N >= 0) n |= geometry::kNeedsNormal;
  if (s.s >= 0 || s.t >= 0 || s.u >= 0 || s.v >= 0 || s.du >= 0 || s.dv >= 0 || s.dPdu >= 0 || s.dPdv >= 0 ||
      !p.textureNames.empty() || p.usesDerivatives)
    n |= geometry::kNeedsParameters;
  return n;
}

void startSurface(ShadingGlobals& g) {
  g.Ci = {};
  g.Oi = g.Os;  // what a shader that never sets Oi leaves: the surface's opacity
}
void storeSurface(Exec& x, const GlobalSlots& s, int lane, ShadingGlobals& out) {
  if (s.Ci >= 0) out.Ci = finiteOr(x.v(s.Ci, lane), {});
  if (s.Oi >= 0) out.Oi = finiteOr(x.v(s.Oi, lane), {1, 1, 1});
}
void startAsIs(ShadingGlobals&) {}
void storeDisplaced(Exec& x, const GlobalSlots& s, int lane, ShadingGlobals& out) {
  if (s.P >= 0) out.P = finiteOr(x.v(s.P, lane), out.P);
  if (s.N >= 0) out.N = core::normalize(finiteOr(x.v(s.N, lane), out.N));
}
void storeVolume(Exec& x, const GlobalSlots& s, int lane, ShadingGlobals& out) {
  if (s.Ci >= 0) out.Ci = finiteOr(x.v(s.Ci, lane), out.Ci);
  if (s.Oi >= 0) out.Oi = finiteOr(x.v(s.Oi, lane), out.Oi);
}

// What every language shader answers alike, over the renderer's interface `Base`.
template <class Base>
class LanguageShaderOf : public Base {
 public:
  explicit LanguageShaderOf(Binding b) : b_(std::move(b)) {}
  bool hasParameter(std::string_view name) const final { return b_.hasParameter(name); }
  geometry::SurfaceNeeds reads() const override { return needsOf(b_.program()); }
  bool runsInBatches() const final { return true; }
  bool gathers() const final { return b_.program().gathers; }

 protected:
  Binding b_;
};


class LanguageDisplacement final : public LanguageShaderOf<shading::DisplacementShader> {
 public:
  using LanguageShaderOf::LanguageShaderOf;
  geometry::SurfaceNeeds reads() const override { return needsOf(b_.program()) | geometry::kNeedsPosition | geometry::kNeedsNormal; }
  void displace(ShadingGlobals& g, ShadingContext& ctx) const override { b_.run(g, &ctx, startAsIs, storeDisplaced); }
  void displaceBatch(shading::ShadingPoints points, shading::ShadingContexts contexts) const override {
    b_.run(points, contexts, startAsIs, storeDisplaced);
  }
};

class LanguageLight final : public LanguageShaderOf<shading::LightShader> {
 public:
  using LanguageShaderOf::LanguageShaderOf;
  bool sameAtEveryPoint() const override { return b_.program().sameAtEveryPoint; }
  shading::Emission illuminate(ShadingGlobals& g, ShadingContext& ctx) const override {
    shading::Emission e;
    ShadingGlobals* points[1] = {&g};
    ShadingContext* contexts[1] = {&ctx};
    illuminateBatch(points, contexts, std::span(&e, 1));
    return e;
  }
  void illuminateBatch(shading::ShadingPoints points, shading::ShadingContexts contexts,
                       std::span<shading::Emission> out) const override {
    size_t next = 0;  // finish runs for the points in order
    b_.run(
        points, contexts, [](ShadingGlobals& start) { start.L = start.Cl = start.Ol = {}; },
        [&](Exec& x, const GlobalSlots& s, int lane, ShadingGlobals& lit) {
          if (s.L >= 0) lit.L = finiteOr(x.v(s.L, lane), {});
          if (s.Cl >= 0) lit.Cl = finiteOr(x.v(s.Cl, lane), {});
          if (s.Ol >= 0) lit.Ol = finiteOr(x.v(s.Ol, lane), {});
          out[next++] = shading::Emission(x.emission[size_t(lane)], x.emissionAngle[size_t(lane)]);
        });
  }
};

// An imager's results: Ci, and alpha as the shader sets it (or as its Oi, averaged, when it
// sets only that, as Aqsis's imagers do).
void storeImaged(Exec& x, const GlobalSlots& s, int lane, ShadingGlobals& out) {
  if (s.Ci >= 0) out.Ci = finiteOr(x.v(s.Ci, lane), out.Ci);
  if (s.alpha >= 0) {
    out.alpha = x.f(s.alpha, lane);
  } else if (s.Oi >= 0) {
    const Vec3f Oi = x.v(s.Oi, lane);
    out.alpha = (Oi.x + Oi.y + Oi.z) / 3;
  }
}


// A shader whose calls are shade() and shadeBatch(): its globals start as `Start` sets them and
// its results are stored by `Store`.
template <class Base, void (*Start)(ShadingGlobals&), void (*Store)(Exec&, const GlobalSlots&, int, ShadingGlobals&)>
class LanguageShaded final : public LanguageShaderOf<Base> {
 public:
  using LanguageShaderOf<Base>::LanguageShaderOf;
  void shade(ShadingGlobals& g, ShadingContext& ctx) const override { this->b_.run(g, &ctx, Start, Store); }
  void shadeBatch(shading::ShadingPoints points, shading::ShadingContexts contexts) const override {
    this->b_.run(points, contexts, Start, Store);
  }
};
using LanguageSurface = LanguageShaded<shading::SurfaceShader, startSurface, storeSurface>;
using LanguageImager = LanguageShaded<shading::ImagerShader, startAsIs, storeImaged>;
using LanguageVolume = LanguageShaded<shading::VolumeShader, startAsIs, storeVolume>;

}  // namespace

void confineShaderFilesToTheJob() { confinedToTheJob = true; }

std::unique_ptr<shading::Shader> bindLanguageShader(std::shared_ptr<const LoadedShader> shader, ShaderKind kind,
                                                    const shading::ShaderSource& source, const rib::DiagnosticSink& sink,
                                                    std::string_view otherwise) {
  const ShaderType type = shader->program->type;
  if (type != typeFor(kind)) {
    rib::report(sink, source.where, source.request, rib::ErrorCode::NoShader, rib::Severity::Warning,
                fmt::format("shader \"{}\" ({}) is a {} shader; {}", source.name, shader->file, slcomp::shaderTypeName(type), otherwise));
    return nullptr;
  }
  Binding b(std::move(shader), source, sink);
  switch (kind) {
    case ShaderKind::Surface: return std::make_unique<LanguageSurface>(std::move(b));
    case ShaderKind::Displacement: return std::make_unique<LanguageDisplacement>(std::move(b));
    case ShaderKind::Light: return std::make_unique<LanguageLight>(std::move(b));
    case ShaderKind::Volume: return std::make_unique<LanguageVolume>(std::move(b));
    case ShaderKind::Imager: return std::make_unique<LanguageImager>(std::move(b));
  }
  return nullptr;
}

}  // namespace ribfarm::slexec
