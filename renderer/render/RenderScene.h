#pragma once
// One frame's scene as the renderer uses it: the Embree scene of every primitive, object
// definitions built once as Embree scenes and placed by each ObjectInstance (Embree allows one
// level of instancing, which is all RIB needs once nested definitions are flattened), the
// lights bound once, and for each Embree geometry what shades it.
#include <embree3/rtcore.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "renderer/geometry/Shape.h"
#include "renderer/render/SolidGeometry.h"
#include "renderer/render/StaticGeometryCache.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/shading/FrameShading.h"
#include "renderer/state/FrameScene.h"

namespace ribfarm::render {

using core::Vec3f;

// What the integrator needs about the primitive behind a geometry id.
struct SceneObject {
  const geometry::Shape* shape = nullptr;
  std::unique_ptr<shading::ObjectShading> shading;  // its shaders, lights and shadow casting
  // Copied out of shading and attributes, as every hit reads them: what the shaders read of
  // a hit, and the attribute colour and opacity in RGB.
  geometry::SurfaceNeeds needs = 0;
  geometry::SurfaceNeeds sameEverywhere = 0;  // Shape::sameEverywhere(): what a hit need not ask the shape for
  Vec3f color{1, 1, 1}, opacity{1, 1, 1};
  bool flipNormals = false;  // Orientation against the handedness of the object's space
  bool oneSided = false;     // Sides 1: back faces are not seen
  bool matte = false;
  bool mayBeTransparent = false;
  // Its shape is the surface its displacement shader moved (DisplacedSurface.h): the shader
  // does not run again at its hits.
  bool displaced = false;
  // Not a matte, and its surface shader runs in batches (Shader::runsInBatches): camera rays'
  // first hits on it are shaded in batches, its displacement and atmosphere with it
  // (Integrator.cpp).
  bool shadedInBatches = false;
  // Its camera rays' first hits share shading per ShadingRate cell (ShadingCells.h).
  float shadingRate = 1;       // ShadingRate (cellRate()): pixels of area a cell covers
  bool smoothShading = false;  // ShadingInterpolation "smooth": cell corners blended
};

// An ObjectInstance, or a primitive whose transform moves during the shutter (placed as an
// Embree instance with motion): where it puts its definition, and what shades each of its
// primitives.
struct SceneInstance {
  struct Placement {
    state::Matrix4 toWorld, toObject;  // instance space <-> world
  };
  Placement placement;                      // at shutter open, or always when static
  std::vector<state::Matrix4> toWorldSteps;  // per Embree time step when moving
  std::vector<std::unique_ptr<SceneObject>> objects;  // by geometry id in the definition's scene
  // A CSG solid, placed where its surfaces are (hits carry SolidGeometry::kInvertedHit).
  SolidGeometry* solid = nullptr;

  // Where the instance is at ray time `time` (Embree's [0,1] over the shutter).
  Placement at(float time) const;
};

class RenderScene {
 public:
  // `cancel`, when given and set, makes long shader loops give up (the render is abandoned).
  RenderScene(RTCDevice device, const state::FrameScene& frame, const rib::DiagnosticSink& sink,
              const shading::ShaderFinder& shaders, const std::atomic<bool>* cancel = nullptr);
  ~RenderScene();
  RenderScene(const RenderScene&) = delete;
  RenderScene& operator=(const RenderScene&) = delete;

  RTCScene embree() const { return scene_; }
  // The instance an Embree hit went through (instID[0]), or nullptr for a direct hit.
  const SceneInstance* instance(unsigned instID) const {
    return instID < instances_.size() ? instances_[instID].get() : nullptr;
  }
  // What was hit: geomID within the instance's definition when `instance` is not null.
  const SceneObject& object(const SceneInstance* instance, unsigned geomID) const {
    return instance ? *instance->objects[geomID] : *objects_[geomID];
  }
  bool anyTransparent() const { return anyTransparent_; }
  // Whether some object is shadedInBatches: else camera rays are shaded one at a time.
  bool anyShadedInBatches() const { return anyShadedInBatches_; }
  // True when some geometry moves or deforms during the shutter: rays need time samples.
  bool moving() const { return moving_; }
  // The frame's lights and shaders.
  const shading::FrameShading& shading() const { return *shading_; }
  shading::FrameShading& shading() { return *shading_; }  // its irradiance caches, filled before the buckets

 private:
  // One object definition as an Embree scene, shared by all its instances.
  struct Definition {
    RTCScene scene = nullptr;
    std::vector<std::unique_ptr<geometry::Shape>> shapes;  // by geometry id
    std::vector<size_t> primitive;                         // by geometry id: the definition's primitive
    std::vector<bool> displaced;                           // by geometry id: whether its shape was displaced
  };

  // Attaches `shape` (deforming when the primitive has motion samples and the shutter is
  // open); returns the Embree geometry id or RTC_INVALID_GEOMETRY_ID.
  // `sampleShape` makes the shape of a later motion sample as `shape` (its second argument) was made.
  using SampleShape = std::function<std::unique_ptr<geometry::Shape>(const rib::Request&, const geometry::Shape&)>;
  unsigned attach(RTCDevice device, RTCScene scene, geometry::Shape& shape, const rib::Request& request,
                  const state::DeformationSamples& deformation, const state::Matrix4& toScene,
                  const SampleShape& sampleShape, const rib::DiagnosticSink& sink);
  // The shape of a primitive placed by objectToWorld: the surface its displacement shader
  // moves (`displaced` set) when state::displacesGeometry says so and its family is diced
  // (geometry::dicedForDisplacement; for the others a warning, and the shader bumps), else
  // the primitive's own. nullptr after reporting why there is none.
  // `primitive` is the request whose reach it is (the first motion sample's).
  std::unique_ptr<geometry::Shape> shapeOf(const rib::Request& request, const rib::Request& primitive, const state::Attributes& a,
                                           const state::Matrix4& objectToWorld, const geometry::Tessellation& tessellation,
                                           const rib::DiagnosticSink& sink, bool& displaced);
  // The tessellation primitive p is diced by: placed by its transform; a deforming one's
  // samples diced alike (SegmentPlan.h).
  geometry::Tessellation tessellationOf(const state::Primitive& p) const;
  // shapeOf() for each further motion sample of `primitive` (attach() asks for them).
  SampleShape motionSamplesOf(const rib::Request& primitive, const state::Attributes& a, const state::Matrix4& objectToWorld,
                              const geometry::Tessellation& tessellation, const rib::DiagnosticSink& sink);
  // How far each displaced primitive moved (in object space), for the shadow casters' bound.
  void noteReach(const rib::Request& primitive, float reach) {
    float& r = displacedReach_[&primitive];
    r = std::fmax(r, reach);
  }
  // An Embree instance of `scene` placed by `toWorld` (moving when it has several samples).
  unsigned placeInstance(RTCDevice device, RTCScene scene, const state::TransformSamples& toWorld,
                         SceneInstance& placed);
  // The primitives of one whole solid (SolidBegin at the top), as one SolidGeometry.
  void placeSolid(RTCDevice device, std::span<const state::Primitive* const> group, const state::Matrix4& worldToCamera,
                  const rib::DiagnosticSink& sink);
  // A run of static primitives from one ReadArchive, from the process's geometry cache.
  void placeCached(RTCDevice device, std::span<const state::Primitive* const> group,
                   const state::Matrix4& worldToCamera, const rib::DiagnosticSink& sink);
  std::unique_ptr<SceneObject> bind(const geometry::Shape* shape, const rib::Request& request, const state::Attributes& a,
                                    const state::Matrix4& objectToCamera, const rib::DiagnosticSink& sink, bool displaced = false);
  // Embree masks for the top-level geometry: shadow rays skip what casts no shadows.
  void applyRayMasks();
  Definition& definition(RTCDevice device, const state::Instance& instance, const rib::DiagnosticSink& sink);

  RTCScene scene_ = nullptr;
  std::unique_ptr<shading::FrameShading> shading_;
  std::vector<std::unique_ptr<geometry::Shape>> shapes_;                         // the frame's own primitives
  std::vector<std::unique_ptr<SceneObject>> objects_;                            // by geometry id
  std::map<const state::ObjectDefinition*, Definition> definitions_;
  std::vector<Definition> movingPrimitives_;  // one scene each, placed by a moving instance
  std::vector<std::shared_ptr<const CachedGeometry>> cached_;  // archives this frame places
  std::vector<std::unique_ptr<SceneInstance>> instances_;                        // by geometry id
  std::vector<std::unique_ptr<SolidGeometry>> solids_;
  bool anyTransparent_ = false;
  bool anyShadedInBatches_ = false;
  bool moving_ = false;
  float shutterOpen_ = 0, shutterClose_ = 0;
  geometry::Tessellation tessellation_;  // the frame's camera, for curved surfaces
  shading::CasterBound::DisplacedReach displacedReach_;
  bool displacing_ = false;  // some primitive asked to be displaced
};

}  // namespace ribfarm::render
