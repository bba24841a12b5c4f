#pragma once
// A shading-language shader bound by a RIB request: the renderer's Shader interfaces
// (Shader.h) over a LoadedShader's program, with the request's parameters typed by the
// shader's declarations. Each batch call (Shader.h) runs the program over many points at once.
#include <memory>
#include <span>

#include "renderer/shading/BoundParameters.h"
#include "renderer/shading/Shader.h"
#include "renderer/slexec/LoadedShader.h"

namespace ribfarm::slexec {

// The instance of `shader` for `source`, as a `kind` shader; nullptr after a warning when the
// shader is of another kind.
std::unique_ptr<shading::Shader> bindLanguageShader(std::shared_ptr<const LoadedShader> shader, shading::ShaderKind kind,
                                                    const shading::ShaderSource& source, const rib::DiagnosticSink& sink,
                                                    std::string_view otherwise);

// For farm workers: from now on, a texture a shading-language shader names (in its code or
// through the RIB, which the farm has checked already) is read only when its name is a
// relative path inside the job (not absolute, no ".."); others are errors and read nothing.
void confineShaderFilesToTheJob();

}  // namespace ribfarm::slexec
