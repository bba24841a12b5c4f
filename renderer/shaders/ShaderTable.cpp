// The table of the shaders written in C++, by name: a new C++ shader is its file, its line in
// Shaders.h and its line here (ShaderRegistry.h declares registeredShaders()).
#include "ShaderRegistry.h"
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

}  // namespace

std::span<const ShaderEntry> registeredShaders() { return kShaders; }

}  // namespace ribfarm::shading
