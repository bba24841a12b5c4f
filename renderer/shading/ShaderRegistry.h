#pragma once
// Shaders by name: those in the shading language found along the shader search path (through
// a ShaderFinder, which the shading-language runtime implements), then the standard
// RenderMan shaders and the thesis shaders written in C++ under renderer/shaders/. Binding
// looks the name up here and checks its kind.
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "Shader.h"
#include "BoundParameters.h"

namespace ribfarm::shading {

struct ShaderEntry {
  std::string_view name;
  ShaderKind kind;
  std::unique_ptr<Shader> (*make)(const ShaderSource&, const rib::DiagnosticSink&);
};

std::span<const ShaderEntry> registeredShaders();
const ShaderEntry* findShader(std::string_view name);

// Shaders that are files on the search path rather than C++ classes.
class ShaderFinder {
 public:
  virtual ~ShaderFinder() = default;
  // nullopt when no shader file of that name is on `source.searchPath`; else its instance as a
  // `kind` shader, or nullptr after reporting why it cannot be used (and `otherwise`).
  virtual std::optional<std::unique_ptr<Shader>> find(ShaderKind kind, const ShaderSource& source,
                                                      const rib::DiagnosticSink& sink, std::string_view otherwise) const = 0;
};

// The instance of shader `source.name` as a `kind` shader (a file `finder` finds first, then
// one written in C++), or nullptr after a warning naming it and saying what happens instead
// (`otherwise`, e.g. "defaultsurface used") when there is no such shader of that kind.
std::unique_ptr<Shader> instantiate(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                    std::string_view otherwise, const ShaderFinder* finder);

template <class T>
std::unique_ptr<T> instantiateAs(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                 std::string_view otherwise, const ShaderFinder* finder) {
  // The kind says which interface the shader implements.
  return std::unique_ptr<T>(static_cast<T*>(instantiate(kind, source, sink, otherwise, finder).release()));
}

}  // namespace ribfarm::shading
