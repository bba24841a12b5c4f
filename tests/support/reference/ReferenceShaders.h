#pragma once
// The standard and thesis shaders written in C++: references for the tests and benchmarks
// that check the shading-language runtime against them (the renderer runs the .sl ones).
// A shader is its file, its line in Shaders.h and its line in ReferenceShaders.cpp.
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "renderer/shading/ShaderRegistry.h"

namespace ribfarm::shading {

struct ReferenceShader {
  std::string_view name;
  ShaderKind kind;
  std::unique_ptr<Shader> (*make)(const ShaderSource&, const rib::DiagnosticSink&);
};

std::span<const ReferenceShader> referenceShaderTable();

// Finds the C++ shader of the name and kind, else what the renderer finds (the search path,
// then the built-in .sl shaders). Given to RenderSettings::shaders.
class ReferenceShaders final : public ShaderFinder {
 public:
  std::optional<std::unique_ptr<Shader>> find(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                              std::string_view otherwise) const override;
};

const ReferenceShaders& referenceShaders();

}  // namespace ribfarm::shading
