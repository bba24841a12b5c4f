#pragma once
// One frame's scene as the renderer uses it: the Embree scene of every primitive, the lights
// bound once, and for each Embree geometry what shades it.
#include <embree3/rtcore.h>

#include <map>
#include <memory>
#include <vector>

#include "Diagnostics.h"
#include "FrameScene.h"
#include "LightShader.h"
#include "Shape.h"
#include "SurfaceShader.h"

namespace ribfarm::render {

// A light bound for the frame.
struct SceneLight {
  std::unique_ptr<LightShader> shader;
  bool shadows = false;  // Attribute "light" "shadows" "on"
};

// What the integrator needs about the primitive behind a geometry id.
struct SceneObject {
  std::unique_ptr<Shape> shape;
  const state::Attributes* attributes = nullptr;
  const SurfaceShader* surface = nullptr;
  std::vector<const SceneLight*> lights;
  bool flipNormals = false;  // Orientation against the handedness of the object's space
  bool oneSided = false;     // Sides 1: back faces are not seen
  bool matte = false;
  bool mayBeTransparent = false;
  bool castsShadows = true;  // Attribute "render" "casts_shadows": anything but "none"
};

class RenderScene {
 public:
  RenderScene(RTCDevice device, const state::FrameScene& frame, const rib::DiagnosticSink& sink);
  ~RenderScene();
  RenderScene(const RenderScene&) = delete;
  RenderScene& operator=(const RenderScene&) = delete;

  RTCScene embree() const { return scene_; }
  const SceneObject& object(unsigned geomID) const { return *objects_[geomID]; }
  bool anyTransparent() const { return anyTransparent_; }
  // True when every object casts shadows, so a shadow ray may stop at any hit.
  bool allCastShadows() const { return allCastShadows_; }
  size_t objectCount() const { return objects_.size(); }

 private:
  RTCScene scene_ = nullptr;
  std::vector<SceneLight> lights_;                                     // per FrameScene light
  std::map<const state::Attributes*, std::unique_ptr<SurfaceShader>> surfaces_;  // per snapshot
  std::vector<std::unique_ptr<SceneObject>> objects_;                  // indexed by geometry id
  bool anyTransparent_ = false;
  bool allCastShadows_ = true;
};

}  // namespace ribfarm::render
