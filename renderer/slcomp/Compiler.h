#pragma once
// The compiler's front door: a shading-language file (or a compiled one, CompiledShader.h)
// in, its checked syntax tree and every message out (as ribslc prints them), in one pass.
#include <filesystem>
#include <memory>
#include <string>

#include "renderer/slcomp/Ast.h"
#include "renderer/slcomp/CompileDiagnostics.h"
#include "renderer/slcomp/Parser.h"
#include "renderer/slcomp/Preprocessor.h"
#include "renderer/slcomp/Symbol.h"

namespace ribfarm::slcomp {

struct CompileOptions {
  PreprocessorOptions preprocessor;
  ParserLimits parser;
};

struct Compilation {
  SourceFiles files;  // first: the tree's locations point into it
  std::vector<Token> tokens;  // after preprocessing (the compiled form is made of them)
  SourceUnit unit;
  SymbolTable symbols;  // what the tree's names are bound to
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.hasErrors(); }
};

// Compiles `text`, read from `file` (its name for messages, its folder for "#include").
std::unique_ptr<Compilation> compileSource(const std::filesystem::path& file, const std::string& text,
                                           const CompileOptions& options);
// Reads and compiles `file`; a file that cannot be read is an error of the compilation.
std::unique_ptr<Compilation> compileFile(const std::filesystem::path& file, const CompileOptions& options);

}  // namespace ribfarm::slcomp
