#pragma once
// Shaders by name, through a ShaderFinder: the shading-language runtime's finds them along the
// shader search path, then among the project's shaders built into the renderer. Binding looks
// the name up there and checks its kind.
#include <memory>
#include <optional>
#include <string_view>

#include "renderer/shading/Shader.h"
#include "renderer/shading/BoundParameters.h"

namespace ribfarm::shading {

class ShaderFinder {
 public:
  virtual ~ShaderFinder() = default;
  // nullopt when it knows no shader of that name; else its instance as a `kind` shader, or
  // nullptr after reporting why it cannot be used (and `otherwise`).
  virtual std::optional<std::unique_ptr<Shader>> find(ShaderKind kind, const ShaderSource& source,
                                                      const rib::DiagnosticSink& sink, std::string_view otherwise) const = 0;
};

// The instance of shader `source.name` as a `kind` shader from `finder`, or nullptr after a
// warning naming it and saying what happens instead (`otherwise`, e.g. "defaultsurface used")
// when there is no such shader of that kind.
std::unique_ptr<Shader> instantiate(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                    std::string_view otherwise, const ShaderFinder* finder);

template <class T>
std::unique_ptr<T> instantiateAs(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                 std::string_view otherwise, const ShaderFinder* finder) {
  // The kind says which interface the shader implements.
  return std::unique_ptr<T>(static_cast<T*>(instantiate(kind, source, sink, otherwise, finder).release()));
}

}  // namespace ribfarm::shading
