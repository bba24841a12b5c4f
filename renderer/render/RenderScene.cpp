#include "renderer/render/RenderScene.h"

#include <limits>
#include <map>

#include "renderer/core/Color.h"
#include "renderer/geometry/BlobbyMotion.h"
#include "renderer/geometry/ClosedSurface.h"
#include "renderer/geometry/DisplacementGrid.h"
#include "renderer/geometry/TessellatedSurface.h"
#include "renderer/geometry/VectorTransforms.h"
#include "renderer/render/DisplacedSurface.h"
#include "renderer/render/EmbreeDevice.h"
#include "renderer/render/ShadingCells.h"
#include "renderer/state/DisplacementBound.h"

namespace ribfarm::render {

using geometry::Shape;

namespace {

void warn(const rib::DiagnosticSink& sink, const rib::SourceLocation& where, std::string_view request, std::string message) {
  rib::report(sink, where, request, rib::ErrorCode::NoShader, rib::Severity::Warning, std::move(message));
}

// RISpec: normals point outward when the orientation's handedness matches the handedness of
// the object's space as seen from (left-handed) camera space.
bool flipsNormals(const std::string& orientation, const state::Matrix4& objectToCamera) {
  bool leftHanded = geometry::determinant3(objectToCamera) > 0;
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

const state::Solid* wholeSolid(const state::Primitive& p) {
  const state::Solid* s = p.solid.get();
  while (s && s->parent) s = s->parent.get();
  return s;
}

template <class T>
void store(std::vector<T>& byId, unsigned id, T value) {
  if (byId.size() <= id) byId.resize(id + 1);
  byId[id] = std::move(value);
}

}  // namespace

std::unique_ptr<SceneObject> RenderScene::bind(const Shape* shape, const rib::Request& request, const state::Attributes& a,
                                               const state::Matrix4& objectToCamera, const rib::DiagnosticSink& sink,
                                               bool displaced) {
  auto object = std::make_unique<SceneObject>();
  object->shape = shape;
  object->displaced = displaced;
  object->shading = shading_->bind(request, a, objectToCamera * shading_->camera().toWorld, sink);
  object->needs = object->shading->needs;
  object->sameEverywhere = shape->sameEverywhere();
  object->color = core::rgb(a.color);
  object->opacity = core::rgb(a.opacity);
  object->flipNormals = flipsNormals(a.orientation, objectToCamera);
  object->oneSided = a.sides == 1;
  object->matte = a.matte;
  object->mayBeTransparent = !opaque(a.opacity) || request.param("Os") != nullptr;
  anyTransparent_ = anyTransparent_ || object->mayBeTransparent;
  const shading::AttributeShaders& shaders = *object->shading->shaders;
  object->shadedInBatches = !a.matte && shaders.surface->runsInBatches();
  anyShadedInBatches_ = anyShadedInBatches_ || object->shadedInBatches;
  object->shadingRate = cellRate(a.shadingRate);
  object->smoothShading = a.shadingInterpolation == "smooth";
  return object;
}

SceneInstance::Placement SceneInstance::at(float time) const {
  if (toWorldSteps.empty()) return placement;
  state::Matrix4 toWorld = geometry::interpolateSteps(toWorldSteps, time);
  auto toObject = toWorld.inverse();  // steps were checked invertible; a blend of them rarely is not
  return toObject ? Placement{toWorld, *toObject} : placement;
}

geometry::Tessellation RenderScene::tessellationOf(const state::Primitive& p) const {
  const geometry::Tessellation placed = tessellation_.placed(p.objectToWorld.first());
  const bool deforms = p.deformation.requests.size() > 1 && shutterClose_ > shutterOpen_;
  return deforms ? placed.planned(std::make_shared<geometry::SegmentPlan>()) : placed;
}

RenderScene::SampleShape RenderScene::motionSamplesOf(const rib::Request& primitive, const state::Attributes& a,
                                                     const state::Matrix4& objectToWorld,
                                                     const geometry::Tessellation& tessellation,
                                                     const rib::DiagnosticSink& sink) {
  return [this, &primitive, &a, objectToWorld, tessellation, &sink](const rib::Request& sample,
                                                                    const Shape& first) -> std::unique_ptr<Shape> {
    // A Blobby's iso-surface differs in topology from sample to sample: its first mesh is
    // carried along by the blobs' motion instead. Displaced, that mesh is made again (the
    // first shape is its diced surface), carried, and diced and displaced as the first was.
    if (primitive.id == rib::RequestId::Blobby && !state::displacesGeometry(a))
      return geometry::carriedBlobby(first, primitive, sample, a, sink);
    tessellation.replayPlan();
    if (primitive.id == rib::RequestId::Blobby) {
      const std::unique_ptr<Shape> surface = geometry::makeBlobby(primitive, a, sink, tessellation);
      const auto* mesh = dynamic_cast<const geometry::TessellatedSurface*>(surface.get());
      const std::optional<rib::Request> carried =
          mesh ? geometry::carriedBlobbyMesh(mesh->request(), primitive, sample) : std::nullopt;
      bool same = false;
      return carried ? shapeOf(*carried, primitive, a, objectToWorld, tessellation, sink, same) : nullptr;
    }
    bool same = false;
    return shapeOf(sample, primitive, a, objectToWorld, tessellation, sink, same);
  };
}

std::unique_ptr<Shape> RenderScene::shapeOf(const rib::Request& request, const rib::Request& primitive, const state::Attributes& a,
                                            const state::Matrix4& objectToWorld, const geometry::Tessellation& tessellation,
                                            const rib::DiagnosticSink& sink, bool& displaced) {
  displaced = false;
  if (!state::displacesGeometry(a)) return geometry::makeShape(request, a, sink, tessellation);
  displacing_ = true;
  const std::unique_ptr<shading::ObjectShading> shading = shading_->bind(request, a, objectToWorld, sink);
  if (!shading->shaders->displacement) return geometry::makeShape(request, a, sink, tessellation);  // refused when bound
  if (!geometry::dicedForDisplacement(request)) {
    rib::report(sink, request, rib::ErrorCode::Unimplement, rib::Severity::Warning,
                "the displacement shader does not move " + std::string(request.name()) +
                    " primitives; it changes the shading normal only (bump)");
    return geometry::makeShape(request, a, sink, tessellation);
  }
  const bool flip = flipsNormals(a.orientation, objectToWorld * shading_->camera().fromWorld);
  float reach = 0;
  auto shape = displacedSurface(request, a, objectToWorld, tessellation, *shading, *shading_, flip, sink, reach);
  displaced = shape != nullptr;
  if (displaced) noteReach(primitive, reach);
  return shape ? std::move(shape) : geometry::makeShape(request, a, sink, tessellation);
}

unsigned RenderScene::attach(RTCDevice device, RTCScene scene, Shape& shape, const rib::Request& request,
                             const state::DeformationSamples& deformation, const state::Matrix4& toScene,
                             const SampleShape& sampleShape, const rib::DiagnosticSink& sink) {
  if (deformation.requests.size() < 2 || !(shutterClose_ > shutterOpen_)) return shape.attach(device, scene, toScene);
  std::string why;
  std::vector<std::unique_ptr<Shape>> later;
  std::vector<const Shape*> samples{&shape};
  if (!shape.canDeform()) why = "deformation motion blur is not supported for " + std::string(request.name());
  for (size_t k = 1; why.empty() && k < deformation.requests.size(); ++k) {
    later.push_back(sampleShape(deformation.requests[k], shape));
    if (!later.back() || !shape.sameTopology(*later.back()))
      why = "the motion samples differ in topology";
    samples.push_back(later.back().get());
  }
  if (!why.empty()) {
    rib::report(sink, request, rib::ErrorCode::Unimplement, rib::Severity::Warning, why + "; the first sample is rendered");
    return shape.attach(device, scene, toScene);
  }
  moving_ = true;
  return shape.attachDeforming(device, scene, toScene, samples, geometry::motionSteps(deformation.times, shutterOpen_, shutterClose_));
}

unsigned RenderScene::placeInstance(RTCDevice device, RTCScene scene, const state::TransformSamples& toWorld,
                                    SceneInstance& placed) {
  std::vector<state::Matrix4> steps{toWorld.first()};
  if (toWorld.moving() && shutterClose_ > shutterOpen_) {
    steps.clear();
    for (const geometry::MotionBlend& b : geometry::motionSteps(toWorld.times, shutterOpen_, shutterClose_))
      steps.push_back(geometry::blend(toWorld.matrices, b));
  }
  for (const state::Matrix4& m : steps)
    if (!m.inverse()) return RTC_INVALID_GEOMETRY_ID;
  placed.placement = {steps.front(), *steps.front().inverse()};
  if (steps.size() > 1) placed.toWorldSteps = steps;

  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(geom, scene);
  rtcSetGeometryTimeStepCount(geom, unsigned(steps.size()));
  for (size_t step = 0; step < steps.size(); ++step) {
    // RenderMan's row-vector matrix, read row by row, is Embree's column-major 4x4.
    float m[16];
    for (int e = 0; e < 16; ++e) m[e] = float(steps[step].elements()[size_t(e)]);
    rtcSetGeometryTransform(geom, unsigned(step), RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, m);
  }
  rtcCommitGeometry(geom);
  unsigned id = rtcAttachGeometry(scene_, geom);
  rtcReleaseGeometry(geom);
  moving_ = moving_ || steps.size() > 1;
  return id;
}

void RenderScene::placeCached(RTCDevice device, std::span<const state::Primitive* const> group,
                              const state::Matrix4& worldToCamera, const rib::DiagnosticSink& sink) {
  std::shared_ptr<const CachedGeometry> g = StaticGeometryCache::process().get(device, group, tessellation_, sink);
  auto placed = std::make_unique<SceneInstance>();
  unsigned id = placeInstance(device, g->scene, state::TransformSamples{}, *placed);
  for (unsigned geom = 0; geom < g->shapes.size(); ++geom) {
    if (!g->shapes[geom]) continue;
    const state::Primitive& p = *group[g->primitive[geom]];
    store(placed->objects, geom, bind(g->shapes[geom].get(), p.request, *p.attributes, p.objectToWorld.first() * worldToCamera, sink));
  }
  store(instances_, id, std::move(placed));
  cached_.push_back(std::move(g));
}

void RenderScene::placeSolid(RTCDevice device, std::span<const state::Primitive* const> group,
                             const state::Matrix4& worldToCamera, const rib::DiagnosticSink& sink) {
  using Operation = state::Solid::Operation;
  // The operations' tree: a node for each SolidBegin, made after its parent, and a leaf for
  // each outermost "primitive" block (a primitive made straight inside an operation is a leaf
  // of its own).
  std::vector<SolidGeometry::Node> nodes;
  std::map<const state::Solid*, int> nodeOf;
  auto nodeFor = [&](const state::Solid* solid) {
    std::vector<const state::Solid*> chain;
    for (const state::Solid* s = solid; s && !nodeOf.count(s); s = s->parent.get()) chain.push_back(s);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int id = int(nodes.size());
      nodes.push_back({(*it)->operation, -1, {}});
      nodeOf[*it] = id;
      if ((*it)->parent) nodes[size_t(nodeOf.at((*it)->parent.get()))].children.push_back(id);
    }
    return nodeOf.at(solid);
  };
  int leaves = 0;
  std::vector<int> leafOf;           // by primitive of the group
  std::vector<int> surfacesOfLeaf;   // how many primitives bound each leaf
  for (const state::Primitive* p : group) {
    const state::Solid* block = nullptr;  // the outermost "primitive" block around p
    for (const state::Solid* s = p->solid.get(); s; s = s->parent.get())
      if (s->operation == Operation::Primitive) block = s;
    int node = 0;
    if (block) {
      node = nodeFor(block);
    } else {
      const int parent = nodeFor(p->solid.get());
      node = int(nodes.size());
      nodes.push_back({Operation::Primitive, -1, {}});
      nodes[size_t(parent)].children.push_back(node);
    }
    if (nodes[size_t(node)].leaf < 0) {
      nodes[size_t(node)].leaf = leaves++;
      surfacesOfLeaf.push_back(0);
    }
    leafOf.push_back(nodes[size_t(node)].leaf);
    ++surfacesOfLeaf[size_t(leafOf.back())];
  }
  const int root = nodeFor(wholeSolid(*group.front()));
  auto solid = std::make_unique<SolidGeometry>(newScene(device), std::move(nodes), root, leaves);
  auto placed = std::make_unique<SceneInstance>();
  placed->solid = solid.get();
  RTCScene leafScene = solid->leaves();
  for (size_t k = 0; k < group.size(); ++k) {
    const state::Primitive& p = *group[k];
    if (surfacesOfLeaf[size_t(leafOf[k])] == 1 && !geometry::enclosesVolume(p.request))
      rib::report(sink, p.request, rib::ErrorCode::BadSolid, rib::Severity::Warning,
                  "this solid's surface is not closed, so its inside along a ray may be wrong");
    if (p.objectToWorld.moving() && shutterClose_ > shutterOpen_)
      rib::report(sink, p.request, rib::ErrorCode::Unimplement, rib::Severity::Warning,
                  "a moving transform inside a solid is not blurred; its first sample is rendered");
    const geometry::Tessellation tessellation = tessellationOf(p);
    bool displaced = false;
    auto shape = shapeOf(p.request, p.request, *p.attributes, p.objectToWorld.first(), tessellation, sink, displaced);
    if (!shape) continue;
    unsigned id = attach(device, leafScene, *shape, p.request, p.deformation, p.objectToWorld.first(),
                         motionSamplesOf(p.request, *p.attributes, p.objectToWorld.first(), tessellation, sink), sink);
    if (id == RTC_INVALID_GEOMETRY_ID) continue;
    solid->addSurface(id, leafOf[k]);
    store(placed->objects, id,
          bind(shape.get(), p.request, *p.attributes, p.objectToWorld.first() * worldToCamera, sink, displaced));
    shapes_.push_back(std::move(shape));
  }
  if (placed->objects.empty()) return;  // no surface to bound it: nothing to see
  const unsigned id = solid->attach(device, scene_);
  store(instances_, id, std::move(placed));
  solids_.push_back(std::move(solid));
}

RenderScene::Definition& RenderScene::definition(RTCDevice device, const state::Instance& instance,
                                                 const rib::DiagnosticSink& sink) {
  auto [it, inserted] = definitions_.try_emplace(instance.object.get());
  Definition& d = it->second;
  if (!inserted) return d;
  d.scene = newScene(device);
  // Shapes take defaults (colour, basis) from attributes: those of the first instance, which
  // the integrator overrides per instance where they matter.
  const auto& prims = instance.object->primitives;
  for (size_t k = 0; k < prims.size(); ++k) {
    const state::Attributes& a = *instance.primitiveAttributes[k];
    const state::Matrix4 toWorld = prims[k].objectToObjectSpace.first() * instance.objectToWorld.first();
    const geometry::Tessellation tessellation = tessellation_.placed(toWorld);
    bool displaced = false;
    auto shape = shapeOf(prims[k].request, prims[k].request, a, toWorld, tessellation, sink, displaced);
    if (!shape) continue;
    if (prims[k].objectToObjectSpace.moving() && shutterClose_ > shutterOpen_)
      rib::report(sink, prims[k].request, rib::ErrorCode::Unimplement, rib::Severity::Warning,
                  "a moving transform inside ObjectBegin is not blurred (Embree allows one instance level); "
                  "its first sample is rendered");
    unsigned id = attach(device, d.scene, *shape, prims[k].request, prims[k].deformation, prims[k].objectToObjectSpace.first(),
                         motionSamplesOf(prims[k].request, a, toWorld, tessellation, sink), sink);
    if (id == RTC_INVALID_GEOMETRY_ID) continue;
    store(d.shapes, id, std::move(shape));
    store(d.primitive, id, k);
    if (d.displaced.size() <= id) d.displaced.resize(id + 1);
    d.displaced[id] = displaced;
  }
  rtcCommitScene(d.scene);
  return d;
}

RenderScene::RenderScene(RTCDevice device, const state::FrameScene& frame, const rib::DiagnosticSink& sink,
                         const shading::ShaderFinder& shaders, const std::atomic<bool>* cancel)
    : shutterOpen_(frame.options.shutterOpen),
      shutterClose_(frame.options.shutterClose),
      tessellation_(frame.worldToCamera.first(), frame.screen.cameraToRaster(),
                    frame.options.projection.name == "perspective" ? frame.options.nearClip
                                                                   : -std::numeric_limits<float>::infinity()) {
  scene_ = newScene(device);
  shading_ = std::make_unique<shading::FrameShading>(frame, sink, &shaders);
  shading_->watchCancel(cancel);
  const state::Matrix4& worldToCamera = frame.worldToCamera.first();
  const bool shutterOpen = shutterClose_ > shutterOpen_;
  // Runs of static primitives from one ReadArchive come from the process's cache.
  std::vector<const state::Primitive*> archived;
  auto placeArchived = [&] {
    if (!archived.empty()) placeCached(device, archived, worldToCamera, sink);
    archived.clear();
  };
  // The primitives of one whole solid, placed together once it ends.
  std::vector<const state::Primitive*> solid;
  auto placeSolidGroup = [&] {
    if (!solid.empty()) placeSolid(device, solid, worldToCamera, sink);
    solid.clear();
  };
  for (const state::Primitive& p : frame.primitives) {
    if (!solid.empty() && wholeSolid(p) != wholeSolid(*solid.back())) placeSolidGroup();
    if (p.solid) {
      solid.push_back(&p);
      continue;
    }
    const bool moves = shutterOpen && (p.objectToWorld.moving() || p.deformation.requests.size() > 1);
    if (p.archive && !moves && !state::displacesGeometry(*p.attributes)) {  // the cache holds no displaced surfaces
      if (!archived.empty() && archived.back()->archive != p.archive) placeArchived();
      archived.push_back(&p);
      continue;
    }
    placeArchived();
    const geometry::Tessellation tessellation = tessellationOf(p);
    bool displaced = false;
    auto shape = shapeOf(p.request, p.request, *p.attributes, p.objectToWorld.first(), tessellation, sink, displaced);
    if (!shape) continue;
    const SampleShape sampleShape = motionSamplesOf(p.request, *p.attributes, p.objectToWorld.first(), tessellation, sink);
    const state::Matrix4 objectToCamera = p.objectToWorld.first() * worldToCamera;
    if (!(shutterOpen && p.objectToWorld.moving())) {
      unsigned id = attach(device, scene_, *shape, p.request, p.deformation, p.objectToWorld.first(), sampleShape, sink);
      if (id == RTC_INVALID_GEOMETRY_ID) continue;
      store(objects_, id, bind(shape.get(), p.request, *p.attributes, objectToCamera, sink, displaced));
      shapes_.push_back(std::move(shape));
      continue;
    }
    // A moving transform: the primitive in its own space, placed by an instance with motion.
    Definition d;
    d.scene = newScene(device);
    unsigned geomID = attach(device, d.scene, *shape, p.request, p.deformation, state::Matrix4(), sampleShape, sink);
    rtcCommitScene(d.scene);
    auto placed = std::make_unique<SceneInstance>();
    unsigned id = geomID == RTC_INVALID_GEOMETRY_ID ? geomID : placeInstance(device, d.scene, p.objectToWorld, *placed);
    if (geomID != RTC_INVALID_GEOMETRY_ID && id == RTC_INVALID_GEOMETRY_ID)
      rib::report(sink, p.request, rib::ErrorCode::Math, rib::Severity::Error,
                  "a motion sample of the transform is singular; the primitive is not rendered");
    if (id != RTC_INVALID_GEOMETRY_ID) {
      store(placed->objects, geomID, bind(shape.get(), p.request, *p.attributes, objectToCamera, sink, displaced));
      store(instances_, id, std::move(placed));
      d.shapes.push_back(std::move(shape));
    }
    movingPrimitives_.push_back(std::move(d));
  }
  placeArchived();
  placeSolidGroup();
  for (const state::Instance& inst : frame.instances) {
    if (inst.primitiveAttributes.size() != inst.object->primitives.size()) continue;
    Definition& d = definition(device, inst, sink);
    auto placed = std::make_unique<SceneInstance>();
    unsigned id = placeInstance(device, d.scene, inst.objectToWorld, *placed);
    if (id == RTC_INVALID_GEOMETRY_ID) {
      warn(sink, {}, "ObjectInstance", "an instance with a singular transform is not rendered");
      continue;
    }
    const state::Matrix4& toWorld = inst.objectToWorld.first();
    for (unsigned geom = 0; geom < d.shapes.size(); ++geom) {
      if (!d.shapes[geom]) continue;
      size_t k = d.primitive[geom];
      const state::ObjectPrimitive& prim = inst.object->primitives[k];
      store(placed->objects, geom,
            bind(d.shapes[geom].get(), prim.request, *inst.primitiveAttributes[k],
                 prim.objectToObjectSpace.first() * toWorld * worldToCamera, sink, d.displaced[geom]));
    }
    store(instances_, id, std::move(placed));
  }
  if (displacing_) shading_->measureDisplacedCasters(frame, displacedReach_);
  applyRayMasks();
  rtcCommitScene(scene_);
}

void RenderScene::applyRayMasks() {
  auto setMask = [&](unsigned id, unsigned mask) {
    RTCGeometry geom = rtcGetGeometry(scene_, id);
    rtcSetGeometryMask(geom, mask);
    rtcCommitGeometry(geom);
  };
  for (unsigned id = 0; id < objects_.size(); ++id)
    if (objects_[id]) setMask(id, shading::rayMask(*objects_[id]->shading));
  for (unsigned id = 0; id < instances_.size(); ++id) {
    if (!instances_[id]) continue;
    unsigned mask = 0;
    bool some = false, all = true;  // of its objects, whether some / all cast shadows
    for (const auto& o : instances_[id]->objects) {
      if (!o) continue;
      unsigned m = shading::rayMask(*o->shading);
      mask |= m;
      some = some || m != shading::kSeenByRays;
      all = all && m != shading::kSeenByRays;
    }
    if (some && !all) {  // the instance's mask cannot tell its casters apart: shadow rays look inside
      mask = shading::kSeenByRays | shading::kPartialCaster;
      shading_->requireShadowWalk();
    }
    setMask(id, mask);
    if (instances_[id]->solid) instances_[id]->solid->setMask(mask);
  }
}

RenderScene::~RenderScene() {
  if (scene_) rtcReleaseScene(scene_);
  for (auto& [object, d] : definitions_)
    if (d.scene) rtcReleaseScene(d.scene);
  for (Definition& d : movingPrimitives_)
    if (d.scene) rtcReleaseScene(d.scene);
}

}  // namespace ribfarm::render
