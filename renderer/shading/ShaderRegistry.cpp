#include "ShaderRegistry.h"

#include <array>

#include "Shaders.h"

namespace ribfarm::shading {
namespace {

using K = ShaderKind;

constexpr ShaderEntry kShaders[] = {
    // RISpec 3.2 appendix A, the standard shaders.
    {"constant", K::Surface, makeConstant},
    {"defaultsurface", K::Surface, makeDefaultSurface},
    {"matte", K::Surface, makeMatte},
    {"metal", K::Surface, makeMetal},
    {"shinymetal", K::Surface, makeShinyMetal},
    {"glass", K::Surface, makeGlass},
    {"plastic", K::Surface, makePlastic},
    {"paintedplastic", K::Surface, makePaintedPlastic},
    {"ambientlight", K::Light, makeAmbientLight},
    {"distantlight", K::Light, makeDistantLight},
    {"pointlight", K::Light, makePointLight},
    {"spotlight", K::Light, makeSpotLight},
    {"arealight", K::Light, makeAreaLight},
    {"fog", K::Volume, makeFog},
    {"depthcue", K::Volume, makeDepthCue},
    {"bumpy", K::Displacement, makeBumpy},
    {"background", K::Imager, makeBackground},
    // PRMan's "broad solar light": distantlight through a cone of directions.
    {"broadsolar", K::Light, makeBroadSolar},
    // The thesis (Miranda 2001), under its names.
    {"cielo", K::Volume, makeCielo},
    {"cielo_trapecio", K::Volume, makeCieloTrapecio},
    {"luzdia", K::Light, makeLuzDia},
    {"nubes", K::Surface, makeNubes},
    {"ladrillo", K::Surface, makeLadrillo},
    {"marmol_azul", K::Surface, makeMarmolAzul},
};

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

std::span<const ShaderEntry> registeredShaders() { return kShaders; }

const ShaderEntry* findShader(std::string_view name) {
  for (const ShaderEntry& e : kShaders)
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
