// ribslc: the shading-language compiler's command line (as slc, aqsl and sdrc are). It
// compiles each .sl to NAME.rso (CompiledShader.h), or with --info describes a shader's
// parameters as sloinfo does.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "renderer/cli/CommandLine.h"
#include "renderer/slcomp/CompiledShader.h"
#include "renderer/slcomp/Compiler.h"
#include "renderer/slcomp/ShaderInterface.h"

using namespace ribfarm;

namespace {

bool writeFile(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!(out << text) || !out.flush()) return false;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  return !ec;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ribslc: compiles RenderMan shading-language (.sl) files to NAME.rso"};
  std::vector<std::string> sources, includes, defines;
  std::string output;
  bool info = false, quiet = false, warningsAreErrors = false;
  app.add_option("sources", sources, "shading-language files (.sl), or compiled ones (.rso) with --info")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-I", includes, "a folder that #include searches (after the source's own)");
  app.add_option("-D", defines, "NAME or NAME=VALUE: a macro defined before the source");
  app.add_option("-o,--output", output, "where the compiled shader goes: a folder, or a file for one source");
  app.add_flag("--info", info, "describe each shader's type and parameters (as sloinfo), compiling nothing");
  app.add_flag("-q,--quiet", quiet, "print errors only, no warnings");
  app.add_flag("--Werror", warningsAreErrors, "fail on warnings too");
  if (auto code = cli::parse(app, argc, argv)) return *code;

  slcomp::CompileOptions options;
  for (const std::string& i : includes) options.preprocessor.includePaths.emplace_back(i);
  for (const std::string& d : defines) {
    size_t eq = d.find('=');
    options.preprocessor.defines.emplace_back(d.substr(0, eq), eq == std::string::npos ? "" : d.substr(eq + 1));
  }
  const bool outputIsFolder = output.empty() || std::filesystem::is_directory(output);
  if (!outputIsFolder && sources.size() > 1) {
    fmt::print(stderr, "ribslc: -o {} names one file, and {} sources are given: name a folder\n", output, sources.size());
    return cli::kExitUsage;
  }
  int failed = 0;
  for (const std::string& source : sources) {
    auto c = slcomp::compileFile(source, options);
    for (const slcomp::Diagnostic& d : c->diagnostics.all())
      if (!quiet || d.level == slcomp::DiagnosticLevel::Error) fmt::print(stderr, "{}\n", d.format());
    const bool warned = !c->diagnostics.all().empty();
    if (!c->ok() || (warningsAreErrors && warned)) {
      ++failed;
      continue;
    }
    if (c->unit.shaders.size() != 1) {
      fmt::print(stderr, "{}: {} shaders are defined here; a file holds one shader\n", source, c->unit.shaders.size());
      ++failed;
      continue;
    }
    const slcomp::ShaderDefinition& shader = c->unit.shaders.front();
    if (info) {
      fmt::print("{}", slcomp::formatInfo(slcomp::describe(shader)));
      continue;
    }
    std::filesystem::path target = outputIsFolder ? std::filesystem::path(output.empty() ? "." : output) /
                                                        (shader.name + std::string(slcomp::kCompiledExtension))
                                                  : std::filesystem::path(output);
    if (!writeFile(target, slcomp::compiledText(*c))) {
      fmt::print(stderr, "ribslc: cannot write {}\n", target.string());
      ++failed;
    }
  }
  return failed ? cli::kExitFailed : cli::kExitOk;
}
