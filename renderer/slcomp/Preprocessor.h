#pragma once
// The C preprocessor that shading-language sources use (as slc, aqsl and sdrc run cpp):
// #include along the include path, object- and function-like #define (with # and ##),
// #undef, #if/#ifdef/#ifndef/#elif/#else/#endif with defined(), #error, #line; #pragma is
// accepted and ignored. It works on tokens and keeps each one's source location, so every
// later message names the file and line the author wrote.
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "renderer/slcomp/CompileDiagnostics.h"
#include "renderer/slcomp/Token.h"

namespace ribfarm::slcomp {

// The names of the files a compilation read; tokens point into it, so it outlives them.
class SourceFiles {
 public:
  const std::string* intern(std::string name);

 private:
  std::deque<std::string> names_;
};

// Reads a file's text: nullopt when there is none (the compiler reads the disk; tests and the
// fuzzer read memory).
using SourceReader = std::function<std::optional<std::string>(const std::filesystem::path&)>;
std::optional<std::string> readSourceFile(const std::filesystem::path& path);

struct PreprocessorOptions {
  std::vector<std::filesystem::path> includePaths;           // -I, then the shader search path
  std::vector<std::pair<std::string, std::string>> defines;  // -D NAME[=VALUE]; "1" without one
  SourceReader read = readSourceFile;
  // Bounds for hostile input: nested includes and the tokens all macro expansion may produce.
  int maxIncludeDepth = 64;
  size_t maxTokens = size_t{1} << 20;
};

// The tokens of `file` (its text `text`) after preprocessing; the last one is EndOfInput.
std::vector<Token> preprocess(const std::filesystem::path& file, const std::string& text,
                              const PreprocessorOptions& options, SourceFiles& files, Diagnostics& diagnostics);

}  // namespace ribfarm::slcomp
