#include "ShaderRegistry.h"

namespace ribfarm::shading {
namespace {

using K = ShaderKind;

std::string_view kindName(ShaderKind k) {
  switch (k) {
    case K::Surface: return "surface";
    case K::Displacement: return "displacement";
    case K::Light: return "light";
    case K::Volume: return "volume";
    case K::Imager: return "imager";
  }
  return "?";
}

}  // namespace

const ShaderEntry* findShader(std::string_view name) {
  for (const ShaderEntry& e : registeredShaders())
    if (e.name == name) return &e;
  return nullptr;
}

std::unique_ptr<Shader> instantiate(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                    std::string_view otherwise, const ShaderFinder* finder) {
  if (finder)
    if (std::optional<std::unique_ptr<Shader>> found = finder->find(kind, source, sink, otherwise)) return std::move(*found);
  const ShaderEntry* e = findShader(source.name);
  if (!e || e->kind != kind) {
    std::string message = "unknown ";
    message.append(kindName(kind)).append(" shader \"").append(source.name).append("\"");
    if (e) message.append(" (it is a ").append(kindName(e->kind)).append(" shader)");
    message.append("; ").append(otherwise);
    rib::report(sink, source.where, source.request, rib::ErrorCode::NoShader, rib::Severity::Warning, message);
    return nullptr;
  }
  return e->make(source, sink);
}

}  // namespace ribfarm::shading
