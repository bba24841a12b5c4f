#include "renderer/shading/ShaderRegistry.h"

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

std::unique_ptr<Shader> instantiate(ShaderKind kind, const ShaderSource& source, const rib::DiagnosticSink& sink,
                                    std::string_view otherwise, const ShaderFinder* finder) {
  if (finder)
    if (std::optional<std::unique_ptr<Shader>> found = finder->find(kind, source, sink, otherwise)) return std::move(*found);
  std::string message = "unknown ";
  message.append(kindName(kind)).append(" shader \"").append(source.name).append("\"; ").append(otherwise);
  rib::report(sink, source.where, source.request, rib::ErrorCode::NoShader, rib::Severity::Warning, message);
  return nullptr;
}

}  // namespace ribfarm::shading
