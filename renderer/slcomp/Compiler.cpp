#include "renderer/slcomp/Compiler.h"

#include <fmt/format.h>

#include "renderer/slcomp/Checker.h"
#include "renderer/slcomp/CompiledShader.h"

namespace ribfarm::slcomp {

std::unique_ptr<Compilation> compileSource(const std::filesystem::path& file, const std::string& text,
                                           const CompileOptions& options) {
  auto c = std::make_unique<Compilation>();
  if (isCompiledText(text)) {
    if (std::optional<std::string> problem = compiledTextProblem(text)) {
      c->diagnostics.error({c->files.intern(file.string()), 1, 1}, *problem);
      return c;
    }
  }
  c->tokens = preprocess(file, text, options.preprocessor, c->files, c->diagnostics);
  c->unit = parse(c->tokens, c->diagnostics, options.parser);
  check(c->unit, c->symbols, c->diagnostics);
  if (c->unit.shaders.empty() && c->unit.functions.empty() && !c->diagnostics.hasErrors())
    c->diagnostics.error({c->files.intern(file.string()), 1, 1}, "no shader is defined in this file");
  return c;
}

std::unique_ptr<Compilation> compileFile(const std::filesystem::path& file, const CompileOptions& options) {
  std::optional<std::string> text = options.preprocessor.read(file);
  if (!text) {
    auto c = std::make_unique<Compilation>();
    c->diagnostics.error({c->files.intern(file.string()), 0, 0}, "cannot read this file");
    return c;
  }
  return compileSource(file, *text, options);
}

}  // namespace ribfarm::slcomp
