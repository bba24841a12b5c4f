#pragma once
// The reference shaders written in C++, one file each; ReferenceShaders.cpp lists them by name.
#include <memory>

#include "renderer/shading/Shader.h"
#include "renderer/shading/BoundParameters.h"

namespace ribfarm::shading {

#define RIBFARM_SHADER(fn) std::unique_ptr<Shader> fn(const ShaderSource& source, const rib::DiagnosticSink& sink)
RIBFARM_SHADER(makeConstant);
RIBFARM_SHADER(makeDefaultSurface);
RIBFARM_SHADER(makeMatte);
RIBFARM_SHADER(makeMetal);
RIBFARM_SHADER(makeShinyMetal);
RIBFARM_SHADER(makeGlass);
RIBFARM_SHADER(makePlastic);
RIBFARM_SHADER(makePaintedPlastic);
RIBFARM_SHADER(makeAmbientLight);
RIBFARM_SHADER(makeDistantLight);
RIBFARM_SHADER(makeBroadSolar);
RIBFARM_SHADER(makePointLight);
RIBFARM_SHADER(makeSpotLight);
RIBFARM_SHADER(makeAreaLight);
RIBFARM_SHADER(makeFog);
RIBFARM_SHADER(makeDepthCue);
RIBFARM_SHADER(makeBumpy);
RIBFARM_SHADER(makeBackground);
RIBFARM_SHADER(makeCielo);
RIBFARM_SHADER(makeCieloTrapecio);
RIBFARM_SHADER(makeLuzDia);
RIBFARM_SHADER(makeNubes);
RIBFARM_SHADER(makeLadrillo);
RIBFARM_SHADER(makeMarmolAzul);
#undef RIBFARM_SHADER

}  // namespace ribfarm::shading
