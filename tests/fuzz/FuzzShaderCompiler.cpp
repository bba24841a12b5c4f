// Fuzz target for the shading-language compiler and the runtime's code generator: any bytes,
// compiled as a .sl (with #include reading nothing), must neither crash nor trip a sanitizer,
// and end in a program or in errors; the compiled form of what compiles must compile again.
#include <cstdint>
#include <string>

#include "renderer/slcomp/CompiledShader.h"
#include "renderer/slcomp/Compiler.h"
#include "renderer/slexec/LoadedShader.h"

namespace slcomp = ribfarm::slcomp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  slcomp::CompileOptions options;
  options.preprocessor.read = [](const std::filesystem::path&) -> std::optional<std::string> { return std::nullopt; };
  options.preprocessor.maxTokens = 1 << 16;  // small bounds keep each run fast
  auto c = slcomp::compileSource("fuzz.sl", text, options);
  if (!c->ok()) return 0;
  if (c->unit.shaders.size() == 1) {
    std::string errors;
    ribfarm::slexec::loadShader("fuzz.sl", text, errors);
    auto again = slcomp::compileSource("fuzz.rso", slcomp::compiledText(*c), options);
    if (!again->ok()) __builtin_trap();  // the compiled form must read back
  }
  return 0;
}
