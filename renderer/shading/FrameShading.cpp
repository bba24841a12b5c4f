#include "renderer/shading/FrameShading.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "renderer/shading/ShaderRegistry.h"

namespace ribfarm::shading {
namespace {

// Parameters the renderer reads from a light's list (RenderMan conventions), not the shader's.
bool rendererLightParameter(const std::string& name) {
  return name == "__category" || name == "__nondiffuse" || name == "__nonspecular";
}

float firstFloat(const rib::Parameter& p) {
  if (p.floats() && !p.floats()->empty()) return p.floats()->front();
  if (p.ints() && !p.ints()->empty()) return float(p.ints()->front());
  return 0;
}

}  // namespace

template <class T>
std::unique_ptr<T> FrameShading::bound(ShaderKind kind, std::string_view request, const state::ShaderBinding& b,
                                       const rib::DiagnosticSink& sink, std::string_view otherwise) const {
  if (!b.bound()) return nullptr;
  return instantiateAs<T>(kind, {request, b.name, &b.params, b.shaderToWorld, b.where, shaderSearchPath_, options_}, sink,
                          otherwise, finder_);
}

ShadowCasting shadowCasting(const state::Attributes& a) {
  std::optional<std::string> mode = a.stringAttribute("render", "casts_shadows");
  if (!mode || *mode == "Os") return ShadowCasting::Os;
  if (*mode == "none") return ShadowCasting::None;
  if (*mode == "shade") return ShadowCasting::Shade;
  return ShadowCasting::Opaque;
}

unsigned rayMask(const ObjectShading& o) {
  switch (o.casts) {
    case ShadowCasting::None: return kSeenByRays;
    case ShadowCasting::Opaque: return kSeenByRays | kOpaqueCaster;
    case ShadowCasting::Os: return kSeenByRays | (o.opaque ? kOpaqueCaster : kPartialCaster);
    case ShadowCasting::Shade: return kSeenByRays | kPartialCaster;
  }
  return kSeenByRays;
}

FrameShading::FrameShading(const state::FrameScene& frame, const rib::DiagnosticSink& sink, const ShaderFinder* finder)
    : finder_(finder), shaderSearchPath_(frame.shaderSearchPath), options_(&frame.options), spaces_(frame) {
  const state::Matrix4& worldToCamera = frame.worldToCamera.first();
  camera_ = {worldToCamera.inverse().value_or(state::Matrix4()), worldToCamera};
  const state::Options& o = frame.options;
  if (auto it = o.options.find("render"); it != o.options.end())
    for (const rib::Parameter& p : it->second)
      if (p.name == "max_raylevel") maxRayLevel_ = std::max(0, int(firstFloat(p)));
  if (auto it = o.options.find("trace"); it != o.options.end())
    for (const rib::Parameter& p : it->second)
      if (p.name == "maxdepth") maxRayLevel_ = std::max(0, int(firstFloat(p)));
  gather_ = frameGatherSettings(o, sink);
  eye_ = geometry::transformPoint(camera_.toWorld, Vec3f{});
  perspective_ = o.projection.name == "perspective";
  nearClip_ = o.nearClip;
  farClip_ = o.farClip > o.nearClip ? o.farClip : o.nearClip + 1;
  auto window = o.effectiveScreenWindow();
  pixelSize_ = (window[1] - window[0]) / float(std::max(1, o.xResolution));
  if (perspective_) {
    float fov = 90;
    for (const rib::Parameter& p : o.projection.params)
      if (p.name == "fov") fov = firstFloat(p);
    pixelSize_ *= std::tan(fov * std::numbers::pi_v<float> / 360);
  }
  bindLights(frame, sink);
  casters_ = shadowCasterBound(frame);
}

void FrameShading::bindLights(const state::FrameScene& frame, const rib::DiagnosticSink& sink) {
  lights_.resize(frame.lights.size());
  for (size_t i = 0; i < frame.lights.size(); ++i) {
    const state::Light& light = frame.lights[i];
    BoundLight& b = lights_[i];
    b.index = int(i);
    b.shadows = light.shadows;
    rib::ParamList own;
    for (const rib::Parameter& p : light.shader.params) {
      if (!rendererLightParameter(p.name)) {
        own.push_back(p);
        continue;
      }
      if (p.name == "__nondiffuse") b.nonDiffuse = firstFloat(p) != 0;
      if (p.name == "__nonspecular") b.nonSpecular = firstFloat(p) != 0;
      if (p.name == "__category" && p.strings() && !p.strings()->empty()) {
        std::stringstream list(p.strings()->front());
        for (std::string c; std::getline(list, c, ',');)
          if (!c.empty()) b.categories.push_back(c);
      }
    }
    ShaderSource source{light.area ? "AreaLightSource" : "LightSource", light.shader.name, &own,
                        light.lightToWorld.first(), light.where, shaderSearchPath_, options_};
    b.shader = instantiateAs<LightShader>(ShaderKind::Light, source, sink, "the light is off", finder_);
    if (b.shader && b.shader->gathers()) b.shadows = false;  // its hemisphere's rays are its shadows
    if (!light.area) continue;
    // The area light's surface: the primitives made while it was the attribute state's area light.
    b.emitter = std::make_unique<AreaEmitter>();
    for (const state::Primitive& p : frame.primitives) {
      if (p.attributes->areaLight != int(i)) continue;
      if (!b.emitter->add(p.request, p.objectToWorld.first()))
        rib::report(sink, p.request, rib::ErrorCode::Unimplement, rib::Severity::Warning,
                    "this primitive cannot be sampled as the surface of area light \"" + light.shader.name +
                        "\" (polygons, patches, disks, spheres and cylinders can)");
      if (auto n = p.attributes->attributes.find("light"); n != p.attributes->attributes.end())
        for (const rib::Parameter& q : n->second)
          if (q.name == "nsamples") b.samples = std::max(1, int(firstFloat(q)));
    }
    b.sampleWeight = (light.areaWeight == state::AreaWeight::Area ? b.emitter->area() : 1.f) / float(b.samples);
    if (b.emitter->empty()) {
      rib::report(sink, light.where, "AreaLightSource", rib::ErrorCode::Consistency, rib::Severity::Warning,
                  "area light \"" + light.shader.name + "\" has no surface to emit from; it is off");
      b.shader.reset();
    }
  }
}

const AttributeShaders& FrameShading::shadersFor(const state::Attributes& a, const rib::DiagnosticSink& sink) {
  auto [it, inserted] = byAttributes_.try_emplace(&a);
  if (!inserted) return *it->second;
  auto s = std::make_unique<AttributeShaders>();
  const rib::DiagnosticSink once = [this, sink](const rib::Diagnostic& d) {
    if (bindingReports_.insert(d.format()).second) sink(d);
  };
  s->surface = bound<SurfaceShader>(ShaderKind::Surface, "Surface", a.surface, once, "defaultsurface used");
  if (!s->surface) {
    state::ShaderBinding fallback;
    fallback.name = "defaultsurface";
    s->surface = bound<SurfaceShader>(ShaderKind::Surface, "Surface", fallback, once, "not used");
  }
  s->displacement = bound<DisplacementShader>(ShaderKind::Displacement, "Displacement", a.displacement, once, "not used");
  s->atmosphere = bound<VolumeShader>(ShaderKind::Volume, "Atmosphere", a.atmosphere, once, "not used");
  s->interior = bound<VolumeShader>(ShaderKind::Volume, "Interior", a.interior, once, "not used");
  s->exterior = bound<VolumeShader>(ShaderKind::Volume, "Exterior", a.exterior, once, "not used");
  it->second = std::move(s);
  return *it->second;
}

std::unique_ptr<ObjectShading> FrameShading::bind(const rib::Request& primitive, const state::Attributes& a,
                                                  const state::Matrix4& objectToWorld, const rib::DiagnosticSink& sink) {
  auto o = std::make_unique<ObjectShading>();
  o->shaders = &shadersFor(a, sink);
  for (int index : a.illuminatedLights)
    if (index >= 0 && size_t(index) < lights_.size() && lights_[size_t(index)].shader)
      o->lights.push_back(&lights_[size_t(index)]);
  o->object = {objectToWorld, objectToWorld.inverse().value_or(state::Matrix4())};
  o->casts = shadowCasting(a);
  // Each attribute not honoured is named once a frame, at the first primitive that has it.
  const rib::DiagnosticSink once = [this, sink](const rib::Diagnostic& d) {
    if (gatherReports_.insert(d.message).second) sink(d);
  };
  o->gather = objectGatherSettings(a, gather_, primitive, once);
  bool opaque = primitive.param("Os") == nullptr;
  for (float f : a.opacity) opaque = opaque && f >= 1;
  o->opaque = opaque;
  if (o->casts == ShadowCasting::Shade || (o->casts == ShadowCasting::Os && !opaque)) partialCasters_ = true;
  const AttributeShaders& s = *o->shaders;
  // Interior and exterior shaders act on traced rays, not on this surface's globals.
  for (const Shader* shader : std::initializer_list<const Shader*>{s.surface.get(), s.displacement.get(), s.atmosphere.get()})
    if (shader) o->needs |= shader->reads();
  for (const rib::Parameter& p : primitive.params) {
    for (const Shader* shader : std::initializer_list<const Shader*>{s.surface.get(), s.displacement.get(),
                                                                       s.atmosphere.get(), s.interior.get(),
                                                                       s.exterior.get()})
      if (shader && shader->hasParameter(p.name)) o->needs |= geometry::kNeedsVariables;
  }
  if (o->gather.maxError > 0)  // the frame's files (BMRT's options) and the object's (Pixie's handle)
    for (const GatherSettings* g : {&gather_, &o->gather}) {
      if (!g->seedFile.empty()) seedFiles_.insert(g->seedFile);
      if (!g->saveFile.empty()) saveFiles_.insert(g->saveFile);
    }
  if (o->gather.maxError > 0 && !gathersFromCache_) {
    gathersFromCache_ = s.surface->gathers() || (s.displacement && s.displacement->gathers()) ||
                        std::any_of(o->lights.begin(), o->lights.end(), [](const BoundLight* l) { return l->shader->gathers(); });
  }
  return o;
}

float FrameShading::pixelFootprint(Vec3f P) const {
  return pixelSize_ * (perspective_ ? core::length(P - eye_) : 1.f);
}

}  // namespace ribfarm::shading
