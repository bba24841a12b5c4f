#pragma once
// Everything about shading that is fixed for one frame: the lights bound once (with their
// area-light surfaces and categories), the shader instances of each attribute state, the
// coordinate systems, the trace depth limit, and the bound of the shadow casters. The scene
// builder asks it for each primitive's ObjectShading; the integrator reads them.
#include <atomic>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "renderer/shading/AreaEmitter.h"
#include "renderer/shading/CasterBound.h"
#include "renderer/shading/CoordinateSystems.h"
#include "renderer/shading/GatherSettings.h"
#include "renderer/shading/IrradianceCache.h"
#include "renderer/shading/ShaderRegistry.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/state/FrameScene.h"
#include "renderer/shading/Shader.h"
#include "renderer/geometry/VectorTransforms.h"

namespace ribfarm::shading {

struct BoundLight {
  std::unique_ptr<LightShader> shader;  // null: an unknown shader (warned about) or no surface
  int index = 0;                        // in FrameScene::lights
  bool shadows = false;                 // Attribute "light" "shadows" "on"
  bool nonDiffuse = false, nonSpecular = false;  // __nondiffuse, __nonspecular
  std::vector<std::string> categories;           // __category, split at commas
  std::unique_ptr<AreaEmitter> emitter;          // area lights: their surface
  int samples = 1;                               // area lights: Attribute "light" "nsamples"
  float sampleWeight = 1;                        // area lights: each sample's share (state::AreaWeight)
};

// The shaders of one attribute state.
struct AttributeShaders {
  std::unique_ptr<SurfaceShader> surface;  // never null: defaultsurface when none is bound
  std::unique_ptr<DisplacementShader> displacement;
  std::unique_ptr<VolumeShader> atmosphere, interior, exterior;
};

// Attribute "render" "casts_shadows" (BMRT): what an object does to shadow rays.
enum class ShadowCasting {
  None,    // nothing
  Opaque,  // blocks them
  Os,      // lets 1 - Os through (the default; the same as opaque for opaque objects)
  Shade    // lets 1 - Oi through, running its surface shader at the hit
};

// What shades one primitive.
struct ObjectShading {
  const AttributeShaders* shaders = nullptr;
  std::vector<const BoundLight*> lights;  // the lights on for it (Illuminate) that can emit
  Space object;                           // "object" space
  ShadowCasting casts = ShadowCasting::Os;
  bool opaque = true;          // Os is one everywhere: shadow rays may stop at it
  // What its shaders read of its hits; kNeedsVariables when a shader has a parameter the
  // primitive gives as a variable.
  geometry::SurfaceNeeds needs = 0;
  GatherSettings gather;  // its occlusion() and indirectdiffuse() calls
};

// Embree ray masks: camera and traced rays see every geometry; shadow rays test only those that
// cast shadows, stopping at any opaque caster and walking through the partial ones.
inline constexpr unsigned kSeenByRays = 1, kOpaqueCaster = 2, kPartialCaster = 4;
unsigned rayMask(const ObjectShading& o);

class FrameShading {
 public:
  // `finder` supplies the shaders by name (null: none, every shader request is refused).
  FrameShading(const state::FrameScene& frame, const rib::DiagnosticSink& sink, const ShaderFinder* finder = nullptr);
  FrameShading(const FrameShading&) = delete;
  const ShaderFinder* finder() const { return finder_; }
  FrameShading& operator=(const FrameShading&) = delete;

  // The shading of a primitive with attributes `a` placed by `objectToWorld`.
  std::unique_ptr<ObjectShading> bind(const rib::Request& primitive, const state::Attributes& a,
                                      const state::Matrix4& objectToWorld, const rib::DiagnosticSink& sink);

  std::span<const BoundLight> lights() const { return lights_; }
  const CoordinateSystems& spaces() const { return spaces_; }
  const Space& camera() const { return camera_; }
  // Option "render" "max_raylevel" (Pixie: "trace" "maxdepth"): how many bounces trace() may
  // go (BMRT's default 4).
  int maxRayLevel() const { return maxRayLevel_; }
  // The frame's irradiance caches (IrradiancePrepass fills them before the buckets render):
  // indirectdiffuse()'s and occlusion()'s. Empty unless gathersFromCache().
  const IrradianceCache& irradianceCache() const { return irradiance_; }
  const IrradianceCache& occlusionCache() const { return occlusion_; }
  IrradianceCache& irradianceCache() { return irradiance_; }
  IrradianceCache& occlusionCache() { return occlusion_; }
  // Whether an object bound so far asks for the cache (maxerror above 0) and has a shader, or
  // a light, that gathers.
  bool gathersFromCache() const { return gathersFromCache_; }
  // The cache files that the objects asking for the cache name (GatherSettings::seedFile,
  // saveFile), by name: the frame has one cache, seeded from every seed file in this order
  // before its pre-pass and saved to every save file after it.
  const std::set<std::string>& cacheSeedFiles() const { return seedFiles_; }
  const std::set<std::string>& cacheSaveFiles() const { return saveFiles_; }
  // The world size of a pixel at P (pixelSize() scaled by the distance from the eye).
  float pixelFootprint(Vec3f P) const;
  // The box around every shadow caster: shadow rays that miss it need not be traced.
  const CasterBound& casters() const { return casters_; }
  // The casters' bound again once the displaced primitives' reach is known (RenderScene).
  void measureDisplacedCasters(const state::FrameScene& frame, const CasterBound::DisplacedReach& reach) {
    casters_ = shadowCasterBound(frame, &reach);
  }
  // World size of one pixel at unit distance from the eye (perspective) or anywhere (orthographic).
  float pixelSize() const { return pixelSize_; }
  bool perspective() const { return perspective_; }
  // The shading language's depth(P): camera z mapped to 0 at the near, 1 at the far clipping plane.
  float depth(Vec3f P) const {
    return (geometry::transformPoint(camera_.fromWorld, P).z - nearClip_) / (farClip_ - nearClip_);
  }
  // Whether some object casts shadows only in part (Os below one or "shade"): shadow rays
  // must then walk their hits instead of stopping at the first.
  bool partialCasters() const { return partialCasters_; }
  // Makes shadow rays walk their hits (an Embree instance mixes casters and non-casters).
  void requireShadowWalk() { partialCasters_ = true; }
  // The render's cancellation flag (RenderSettings::cancel; null: never): a shader's long
  // loop reads it, since one bucket of a heavy shader can run for minutes.
  void watchCancel(const std::atomic<bool>* cancel) { cancel_ = cancel; }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }

 private:
  const AttributeShaders& shadersFor(const state::Attributes& a, const rib::DiagnosticSink& sink);
  // The shader bound by `request` (Surface, Atmosphere, ...), or nullptr.
  template <class T>
  std::unique_ptr<T> bound(ShaderKind kind, std::string_view request, const state::ShaderBinding& b,
                           const rib::DiagnosticSink& sink, std::string_view otherwise) const;
  void bindLights(const state::FrameScene& frame, const rib::DiagnosticSink& sink);
  void boundCasters(const state::FrameScene& frame);

  const ShaderFinder* finder_;
  std::string shaderSearchPath_;
  const state::Options* options_;
  std::vector<BoundLight> lights_;
  std::map<const state::Attributes*, std::unique_ptr<AttributeShaders>> byAttributes_;
  // What binding shaders has reported this frame. One Surface request is bound again for every
  // attribute block under it (each has its own attribute state); it is reported once.
  std::set<std::string> bindingReports_;
  std::set<std::string> gatherReports_;  // the gathering attributes not honoured, named once a frame
  CoordinateSystems spaces_;
  Space camera_;
  int maxRayLevel_ = 4;
  GatherSettings gather_;
  IrradianceCache irradiance_, occlusion_;
  bool gathersFromCache_ = false;
  std::set<std::string> seedFiles_, saveFiles_;
  Vec3f eye_;
  CasterBound casters_;
  float pixelSize_ = 1;
  float nearClip_ = 0, farClip_ = 1;
  bool perspective_ = true;
  bool partialCasters_ = false;
  const std::atomic<bool>* cancel_ = nullptr;
};

// Attribute "render" "casts_shadows" of an attribute state.
ShadowCasting shadowCasting(const state::Attributes& a);

}  // namespace ribfarm::shading
