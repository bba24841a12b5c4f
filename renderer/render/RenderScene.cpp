#include "RenderScene.h"

namespace ribfarm::render {
namespace {

void warn(const rib::DiagnosticSink& sink, const rib::SourceLocation& where, std::string_view request, std::string message) {
  rib::report(sink, where, request, rib::ErrorCode::NoShader, rib::Severity::Warning, std::move(message));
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

template <class T>
void store(std::vector<T>& byId, unsigned id, T value) {
  if (byId.size() <= id) byId.resize(id + 1);
  byId[id] = std::move(value);
}

}  // namespace

std::unique_ptr<SceneObject> RenderScene::bind(const Shape* shape, const rib::Request& request, const state::Attributes& a,
                                               const state::Matrix4& objectToCamera, const rib::DiagnosticSink& sink) {
  auto object = std::make_unique<SceneObject>();
  object->shape = shape;
  object->attributes = &a;
  auto [it, inserted] = surfaces_.try_emplace(&a);
  if (inserted) {
    it->second = makeSurfaceShader(a.surface);
    if (!it->second) {
      warn(sink, request.where, "Surface", "unknown surface shader \"" + a.surface.name + "\"; defaultsurface used");
      it->second = makeSurfaceShader({});
    }
  }
  object->surface = it->second.get();
  for (int index : a.illuminatedLights)
    if (index >= 0 && size_t(index) < lights_.size() && lights_[size_t(index)].shader) object->lights.push_back(&lights_[size_t(index)]);
  object->flipNormals = flipsNormals(a.orientation, objectToCamera);
  object->oneSided = a.sides == 1;
  object->matte = a.matte;
  object->mayBeTransparent = !opaque(a.opacity) || request.param("Os") != nullptr;
  object->castsShadows = a.stringAttribute("render", "casts_shadows") != "none";
  anyTransparent_ = anyTransparent_ || object->mayBeTransparent;
  allCastShadows_ = allCastShadows_ && object->castsShadows;
  return object;
}

RenderScene::Definition& RenderScene::definition(RTCDevice device, const state::Instance& instance,
                                                 const rib::DiagnosticSink& sink) {
  auto [it, inserted] = definitions_.try_emplace(instance.object.get());
  Definition& d = it->second;
  if (!inserted) return d;
  d.scene = rtcNewScene(device);
  // Shapes take defaults (colour, basis) from attributes: those of the first instance, which
  // the integrator overrides per instance where they matter.
  const auto& prims = instance.object->primitives;
  for (size_t k = 0; k < prims.size(); ++k) {
    const state::Attributes& a = *instance.primitiveAttributes[k];
    auto shape = makeShape(prims[k].request, a, sink);
    if (!shape) continue;
    unsigned id = shape->attach(device, d.scene, prims[k].objectToObjectSpace.first());
    if (id == RTC_INVALID_GEOMETRY_ID) continue;
    store(d.shapes, id, std::move(shape));
    store(d.primitive, id, k);
  }
  rtcCommitScene(d.scene);
  return d;
}

RenderScene::RenderScene(RTCDevice device, const state::FrameScene& frame, const rib::DiagnosticSink& sink) {
  scene_ = rtcNewScene(device);
  for (const state::Light& light : frame.lights) {
    lights_.push_back({light.area ? nullptr : makeLightShader(light), light.shadows});
    if (!light.area && !lights_.back().shader) warn(sink, {}, "LightSource", "unknown light shader \"" + light.shader.name + "\"; the light is off");
  }
  const state::Matrix4& worldToCamera = frame.worldToCamera.first();
  for (const state::Primitive& p : frame.primitives) {
    auto shape = makeShape(p.request, *p.attributes, sink);
    if (!shape) continue;
    unsigned id = shape->attach(device, scene_, p.objectToWorld.first());
    if (id == RTC_INVALID_GEOMETRY_ID) continue;
    store(objects_, id, bind(shape.get(), p.request, *p.attributes, p.objectToWorld.first() * worldToCamera, sink));
    shapes_.push_back(std::move(shape));
  }
  for (const state::Instance& inst : frame.instances) {
    const state::Matrix4& toWorld = inst.objectToWorld.first();
    auto toObject = toWorld.inverse();
    if (!toObject || inst.primitiveAttributes.size() != inst.object->primitives.size()) {
      warn(sink, {}, "ObjectInstance", "an instance with a singular transform is not rendered");
      continue;
    }
    Definition& d = definition(device, inst, sink);
    auto placed = std::make_unique<SceneInstance>();
    placed->toWorld = toWorld;
    placed->toObject = *toObject;
    for (unsigned id = 0; id < d.shapes.size(); ++id) {
      if (!d.shapes[id]) continue;
      size_t k = d.primitive[id];
      const state::ObjectPrimitive& prim = inst.object->primitives[k];
      store(placed->objects, id,
            bind(d.shapes[id].get(), prim.request, *inst.primitiveAttributes[k],
                 prim.objectToObjectSpace.first() * toWorld * worldToCamera, sink));
    }
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(geom, d.scene);
    // RenderMan's row-vector matrix, read row by row, is Embree's column-major 4x4.
    float m[16];
    for (int e = 0; e < 16; ++e) m[e] = float(toWorld.elements()[size_t(e)]);
    rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, m);
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    store(instances_, id, std::move(placed));
  }
  rtcCommitScene(scene_);
}

RenderScene::~RenderScene() {
  if (scene_) rtcReleaseScene(scene_);
  for (auto& [object, d] : definitions_)
    if (d.scene) rtcReleaseScene(d.scene);
}

}  // namespace ribfarm::render
