#include "renderer/slexec/LanguageShaders.h"

#include <filesystem>
#include <map>
#include <mutex>

#include <fmt/format.h>

#include "renderer/slcomp/Preprocessor.h"
#include "renderer/slexec/LanguageShader.h"
#include "renderer/state/ArchiveResolver.h"
#include "shaders/StandardShaders.h"

namespace ribfarm::slexec {
namespace {

struct Cached {
  std::shared_ptr<const LoadedShader> shader;
  std::string errors;
};

// One compilation per file contents: every frame, thread and attribute state shares it, and so
// do copies of one file at other paths (a worker's task folders), under the first one's name.
class ShaderCache {
 public:
  // The shader at `path`, read again only when its size or time changed: one Surface request
  // is bound under every attribute state that inherits it. nullopt when it cannot be read.
  std::optional<Cached> at(const std::string& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const auto time = std::filesystem::last_write_time(path, ec);
    if (ec) return std::nullopt;
    {
      std::lock_guard lock(mutex_);
      auto seen = byPath_.find(path);
      if (seen != byPath_.end() && seen->second.size == size && seen->second.time == time) return seen->second.cached;
    }
    std::optional<std::string> text = slcomp::readSourceFile(path);
    if (!text) return std::nullopt;
    Cached c = get(path, *text);
    std::lock_guard lock(mutex_);
    if (byPath_.size() >= kKept) byPath_.clear();  // stale stamps cost a read, nothing more
    byPath_[path] = {size, time, c};
    return c;
  }

  // A shader built into the renderer, compiled once per process.
  Cached standard(const shaders::StandardShader& s) { return get(std::string(s.source), std::string(s.compiled)); }

 private:
  // A copy: another thread may let the entry go once the lock is released.
  Cached get(const std::string& path, const std::string& text) {
    std::lock_guard lock(mutex_);
    // A long-lived worker sees the shaders of many jobs: past the bound, those no frame holds
    // any more are let go.
    if (byContents_.size() >= kKept)
      std::erase_if(byContents_, [](const auto& e) { return !e.second.shader || e.second.shader.use_count() == 1; });
    auto [it, inserted] = byContents_.try_emplace(text);
    if (inserted) it->second.shader = loadShader(path, text, it->second.errors);
    return it->second;
  }

  struct Stamped {
    uintmax_t size;
    std::filesystem::file_time_type time;
    Cached cached;
  };
  static constexpr size_t kKept = 256;
  std::mutex mutex_;
  std::map<std::string, Cached, std::less<>> byContents_;
  std::map<std::string, Stamped, std::less<>> byPath_;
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
  auto bind = [&](const Cached& c, std::string_view path) -> std::unique_ptr<shading::Shader> {
    if (c.shader) return bindLanguageShader(c.shader, kind, source, sink, otherwise);
    rib::report(sink, source.where, source.request, rib::ErrorCode::BadFile, rib::Severity::Error,
                fmt::format("shader \"{}\" ({}) does not compile; {}:\n{}", source.name, path, otherwise,
                            std::string_view(c.errors).substr(0, c.errors.find_last_not_of('\n') + 1)));
    return nullptr;
  };
  for (const std::string& candidate : candidates(source.name)) {
    std::optional<std::string> path = state::resolveArchive(candidate, source.where.file, searchPath);
    if (!path) continue;
    if (std::optional<Cached> found = cache().at(*path)) return bind(*found, *path);
  }
  if (const shaders::StandardShader* standard = shaders::findStandardShader(source.name))
    return bind(cache().standard(*standard), standard->source);
  return std::nullopt;
}

const LanguageShaders& languageShaders() {
  static const LanguageShaders finder;
  return finder;
}

}  // namespace ribfarm::slexec
