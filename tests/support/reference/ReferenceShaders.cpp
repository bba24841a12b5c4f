#include "tests/support/reference/ReferenceShaders.h"

#include <algorithm>

#include "renderer/slexec/LanguageShaders.h"
#include "tests/support/reference/Shaders.h"

namespace ribfarm::shading {
namespace {

using K = ShaderKind;

constexpr ReferenceShader kShaders[] = {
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

}  // namespace

std::span<const ReferenceShader> referenceShaderTable() { return kShaders; }

std::optional<std::unique_ptr<Shader>> ReferenceShaders::find(ShaderKind kind, const ShaderSource& source,
                                                              const rib::DiagnosticSink& sink, std::string_view otherwise) const {
  auto it = std::find_if(std::begin(kShaders), std::end(kShaders), [&](const ReferenceShader& e) { return e.name == source.name; });
  if (it != std::end(kShaders) && it->kind == kind) return it->make(source, sink);
  return slexec::languageShaders().find(kind, source, sink, otherwise);
}

const ReferenceShaders& referenceShaders() {
  static const ReferenceShaders finder;
  return finder;
}

}  // namespace ribfarm::shading
