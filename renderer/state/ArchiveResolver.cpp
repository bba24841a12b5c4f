#include "renderer/state/ArchiveResolver.h"

#include <filesystem>
#include <vector>

namespace ribfarm::state {
namespace {

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= path.size()) {
    size_t colon = path.find(':', start);
    if (colon == std::string::npos) colon = path.size();
    if (colon > start) parts.push_back(path.substr(start, colon - start));
    start = colon + 1;
  }
  return parts;
}

bool isRegularFile(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

}  // namespace

void SearchPaths::set(const std::string& category, const std::string& value) {
  std::string previous = get(category);
  std::string expanded;
  for (const std::string& part : splitPath(value)) {
    if (!expanded.empty()) expanded += ':';
    expanded += part == "&" ? previous : part;
  }
  paths_[category] = expanded;
}

std::string SearchPaths::get(const std::string& category) const {
  auto it = paths_.find(category);
  return it == paths_.end() ? std::string("@") : it->second;
}

std::optional<std::string> resolveArchive(const std::string& name, const std::string& includingFile,
                                          const std::string& searchPath) {
  namespace fs = std::filesystem;
  fs::path file(name);
  if (file.is_absolute()) return isRegularFile(file) ? std::optional(name) : std::nullopt;
  bool fromFile = !includingFile.empty() && includingFile != "<stdin>" && includingFile != "<stream>";
  fs::path includingDir = fromFile ? fs::path(includingFile).parent_path() : fs::path();
  std::vector<fs::path> candidates;
  if (fromFile) candidates.push_back(includingDir / file);
  for (const std::string& dir : splitPath(searchPath)) {
    if (dir == "@") {
      if (fromFile) candidates.push_back(includingDir / file);
      candidates.push_back(file);
    } else {
      // A relative entry is tried next to the including file first: a RIB and its archives
      // travel together to whichever farm host renders them, whatever its working directory.
      if (fromFile && fs::path(dir).is_relative()) candidates.push_back(includingDir / dir / file);
      candidates.push_back(fs::path(dir) / file);
    }
  }
  for (const fs::path& c : candidates)
    if (isRegularFile(c)) return c.lexically_normal().string();
  return std::nullopt;
}

}  // namespace ribfarm::state
