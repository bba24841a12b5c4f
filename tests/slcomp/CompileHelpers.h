#pragma once
// Compiling a shader from memory in tests: its messages, one string each.
#include <map>
#include <string>
#include <vector>

#include "renderer/slcomp/Compiler.h"

namespace ribfarm::slcomp::testing {

// Compiles `text` as "test.sl", with `files` as the other files #include may read.
inline std::unique_ptr<Compilation> compileText(const std::string& text, std::map<std::string, std::string> files = {},
                                                CompileOptions options = {}) {
  options.preprocessor.read = [files](const std::filesystem::path& p) -> std::optional<std::string> {
    auto found = files.find(p.lexically_normal().string());
    if (found == files.end()) return std::nullopt;
    return found->second;
  };
  return compileSource("test.sl", text, options);
}

inline std::vector<std::string> messages(const Compilation& c) {
  std::vector<std::string> out;
  for (const Diagnostic& d : c.diagnostics.all()) out.push_back(d.format());
  return out;
}

}  // namespace ribfarm::slcomp::testing
