#include "RenderScene.h"

namespace ribfarm::render {
namespace {

void warn(const rib::DiagnosticSink& sink, const rib::SourceLocation& where, std::string_view request, std::string message) {
  rib::report(sink, where, request, rib::ErrorCode::NoShader, rib::Severity::Warning, std::move(message));
}

double determinant3(const state::Matrix4& m) {
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

// RISpec: normals point outward when the orientation's handedness matches the handedness of
// the object's space as seen from (left-handed) camera space.
bool flipsNormals(const std::string& orientation, const state::Matrix4& objectToCamera) {
  bool leftHanded = determinant3(objectToCamera) > 0;
  if (orientation == "inside") return true;
  if (orientation == "lh") return !leftHanded;
  if (orientation == "rh") return leftHanded;
  return false;  // "outside": the current handedness
}

bool opaque(const std::vector<float>& opacity) {
  for (float o : opacity)
    if (o < 1) return false;
  return true;
}

}  // namespace

RenderScene::RenderScene(RTCDevice device, const state::FrameScene& frame, const rib::DiagnosticSink& sink) {
  scene_ = rtcNewScene(device);
  for (const state::Light& light : frame.lights) {
    lights_.push_back({light.area ? nullptr : makeLightShader(light), light.shadows});
    if (!light.area && !lights_.back().shader) warn(sink, {}, "LightSource", "unknown light shader \"" + light.shader.name + "\"; the light is off");
  }
  for (const state::Primitive& p : frame.primitives) {
    const state::Attributes& a = *p.attributes;
    auto shape = makeShape(p.request, a, sink);
    if (!shape) continue;
    unsigned id = shape->attach(device, scene_, p.objectToWorld.first());
    if (id == RTC_INVALID_GEOMETRY_ID) continue;
    auto object = std::make_unique<SceneObject>();
    object->shape = std::move(shape);
    object->attributes = &a;
    auto [it, inserted] = surfaces_.try_emplace(&a);
    if (inserted) {
      it->second = makeSurfaceShader(a.surface);
      if (!it->second) {
        warn(sink, p.request.where, "Surface", "unknown surface shader \"" + a.surface.name + "\"; defaultsurface used");
        it->second = makeSurfaceShader({});
      }
    }
    object->surface = it->second.get();
    for (int index : a.illuminatedLights)
      if (index >= 0 && size_t(index) < lights_.size() && lights_[size_t(index)].shader) object->lights.push_back(&lights_[size_t(index)]);
    object->flipNormals = flipsNormals(a.orientation, p.objectToWorld.first() * frame.worldToCamera.first());
    object->oneSided = a.sides == 1;
    object->matte = a.matte;
    object->mayBeTransparent = !opaque(a.opacity) || p.request.param("Os") != nullptr;
    anyTransparent_ = anyTransparent_ || object->mayBeTransparent;
    object->castsShadows = a.stringAttribute("render", "casts_shadows") != "none";
    allCastShadows_ = allCastShadows_ && object->castsShadows;
    if (objects_.size() <= id) objects_.resize(id + 1);
    objects_[id] = std::move(object);
  }
  if (!frame.instances.empty())
    warn(sink, {}, "ObjectInstance", std::to_string(frame.instances.size()) + " object instances are not rendered yet");
  rtcCommitScene(scene_);
}

RenderScene::~RenderScene() {
  if (scene_) rtcReleaseScene(scene_);
}

}  // namespace ribfarm::render
