#include "LanguageShaders.h"

#include <map>
#include <mutex>

#include <fmt/format.h>

#include "ArchiveResolver.h"
#include "LanguageShader.h"
#include "Preprocessor.h"

namespace ribfarm::slexec {
namespace {

struct Cached {
  std::string text;
  std::shared_ptr<const LoadedShader> shader;
  std::string errors;
};

// One compilation per file contents: every frame, thread and attribute state shares it.
class ShaderCache {
 public:
  const Cached& get(const std::string& path, std::string text) {
    std::lock_guard lock(mutex_);
    Cached& c = byPath_[path];
    if ((!c.shader && c.errors.empty()) || c.text != text) {
      c.errors.clear();
      c.shader = loadShader(path, text, c.errors);
      c.text = std::move(text);
    }
    return c;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, Cached> byPath_;
};

ShaderCache& cache() {
  static ShaderCache c;
  return c;
}

std::vector<std::string> candidates(const std::string& name) {
  if (name.ends_with(".sl") || name.ends_with(".rso")) return {name};
  return {name + ".sl", name + ".rso"};
}

}  // namespace

std::optional<std::unique_ptr<shading::Shader>> LanguageShaders::find(shading::ShaderKind kind, const shading::ShaderSource& source,
                                                                       const rib::DiagnosticSink& sink,
                                                                       std::string_view otherwise) const {
  const std::string searchPath = source.searchPath.empty() ? std::string("@") : std::string(source.searchPath);
  for (const std::string& candidate : candidates(source.name)) {
    std::optional<std::string> path = state::resolveArchive(candidate, source.where.file, searchPath);
    if (!path) continue;
    std::optional<std::string> text = slcomp::readSourceFile(*path);
    if (!text) continue;
    const Cached& c = cache().get(*path, std::move(*text));
    if (!c.shader) {
      rib::report(sink, source.where, source.request, rib::ErrorCode::BadFile, rib::Severity::Error,
                  fmt::format("shader \"{}\" ({}) does not compile; {}:\n{}", source.name, *path, otherwise,
                              std::string_view(c.errors).substr(0, c.errors.find_last_not_of('\n') + 1)));
      return std::unique_ptr<shading::Shader>();
    }
    return bindLanguageShader(c.shader, kind, source, sink, otherwise);
  }
  return std::nullopt;
}

const LanguageShaders& languageShaders() {
  static const LanguageShaders finder;
  return finder;
}

}  // namespace ribfarm::slexec
