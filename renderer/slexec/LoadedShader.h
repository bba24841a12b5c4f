#pragma once
// A shading-language shader ready to bind: its compilation (which the program's source
// locations point into) and its program, shared by every instance and thread.
#include <cstdint>
#include <memory>

#include "renderer/slcomp/Compiler.h"
#include "renderer/slexec/Program.h"

namespace ribfarm::slexec {

struct LoadedShader {
  std::unique_ptr<slcomp::Compilation> compilation;
  std::unique_ptr<Program> program;
  uint64_t serial = 0;  // tells programs apart in per-thread caches (addresses are reused)
  std::string file;     // where it was read from, for messages
};

// Compiles `text` (a .sl or .rso read from `file`): the shader, or nullptr with the compiler's
// messages in `errors` (one per line). Warnings are left out.
std::shared_ptr<const LoadedShader> loadShader(const std::string& file, const std::string& text, std::string& errors);

}  // namespace ribfarm::slexec
