#pragma once
// Shaders by name: the standard RenderMan shaders and the thesis shaders, each written in C++
// under renderer/shaders/. Binding looks the name up here and checks its kind.
#include <memory>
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

// The instance of shader `source.name` as a `kind` shader, or nullptr after a warning naming
// it and saying what happens instead (`otherwise`, e.g. "defaultsurface used") when there is no
// such shader of that kind.
std::unique_ptr<Shader> instantiate(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                    std::string_view otherwise);

template <class T>
std::unique_ptr<T> instantiateAs(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                 std::string_view otherwise) {
  // The registry's kind says which interface the entry's shader implements.
  return std::unique_ptr<T>(static_cast<T*>(instantiate(kind, source, sink, otherwise).release()));
}

}  // namespace ribfarm::shading
