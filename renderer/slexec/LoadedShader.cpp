#include "renderer/slexec/LoadedShader.h"

#include <atomic>

#include "renderer/slcomp/CompiledShader.h"
#include "renderer/slexec/CodeGenerator.h"

namespace ribfarm::slexec {

std::shared_ptr<const LoadedShader> loadShader(const std::string& file, const std::string& text, std::string& errors) {
  auto loaded = std::make_shared<LoadedShader>();
  loaded->file = file;
  slcomp::CompileOptions options;
  loaded->compilation = slcomp::compileSource(file, text, options);
  slcomp::Compilation& c = *loaded->compilation;
  if (c.ok() && c.unit.shaders.size() == 1) loaded->program = generate(c, c.unit.shaders.front());
  if (c.ok() && c.unit.shaders.size() > 1)
    c.diagnostics.error({c.files.intern(file), 1, 1}, "a file holds one shader, and this one defines several");
  if (!loaded->program) {
    for (const slcomp::Diagnostic& d : c.diagnostics.all())
      if (d.level == slcomp::DiagnosticLevel::Error) errors += d.format() + "\n";
    if (errors.empty()) errors = file + ": defines no shader\n";
    return nullptr;
  }
  loaded->program->hash = slcomp::isCompiledText(text) ? slcomp::compiledHash(text) : slcomp::compiledHash(slcomp::compiledText(c));
  static std::atomic<uint64_t> serials{1};
  loaded->serial = serials++;
  return loaded;
}

}  // namespace ribfarm::slexec
