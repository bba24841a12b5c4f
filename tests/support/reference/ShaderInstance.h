#pragma once
// The common part of every shader written in C++ here: its bound parameters and the space it
// was bound in. A shader is `class X final : public ShaderInstance<SurfaceShader, XParams>`
// with a table of XParams' members; its methods read `params(g, scratch)`.
#include "renderer/shading/Shader.h"
#include "renderer/shading/BoundParameters.h"

namespace ribfarm::shading {

template <class Interface, class P>
class ShaderInstance : public Interface {
 public:
  ShaderInstance(std::span<const ParamSpec<P>> specs, const ShaderSource& source, const rib::DiagnosticSink& sink)
      : params_(specs, source, sink),
        shaderToWorld_(source.shaderToWorld),
        worldToShader_(source.shaderToWorld.inverse().value_or(state::Matrix4())) {}
  bool hasParameter(std::string_view name) const override { return params_.has(name); }

 protected:
  // The parameters at this shading point (varying ones from the primitive's variables).
  const P& params(const ShadingGlobals& g, P& scratch) const { return params_.at(g, scratch); }
  const P& params() const { return params_.bound(); }

  BoundParameters<P> params_;
  state::Matrix4 shaderToWorld_, worldToShader_;  // "shader" space
};

}  // namespace ribfarm::shading
