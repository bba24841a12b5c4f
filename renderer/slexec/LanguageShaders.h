#pragma once
// The shaders written in the shading language, found by name along Option "searchpath"
// "shader" (NAME.sl, then NAME.rso; a relative entry next to the RIB first, as archives are)
// and compiled once per process for each file's contents; then the project's shaders built into
// the renderer (StandardShaders.h). The renderer's ShaderFinder.
#include "renderer/shading/ShaderRegistry.h"

namespace ribfarm::slexec {

class LanguageShaders final : public shading::ShaderFinder {
 public:
  std::optional<std::unique_ptr<shading::Shader>> find(shading::ShaderKind kind, const shading::ShaderSource& source,
                                                       const rib::DiagnosticSink& sink, std::string_view otherwise) const override;
};

// The process's finder: its cache of compiled shaders lives as long as the process.
const LanguageShaders& languageShaders();

}  // namespace ribfarm::slexec
