#include "server/OutputRoots.h"

#include <stdexcept>

namespace ribfarm::server {
namespace fs = std::filesystem;

namespace {

// Absolute, ".." removed lexically first (so "dir/missing/../link" cannot hide a link from the
// resolution), then every symbolic link of the part that exists resolved.
fs::path resolvedPath(const fs::path& path, std::error_code& ec) {
  fs::path p = fs::absolute(path, ec);
  if (ec) return {};
  p = fs::weakly_canonical(p.lexically_normal(), ec);
  if (ec) return {};
  p = p.lexically_normal();
  if (p.has_relative_path() && p.filename().empty()) p = p.parent_path();  // no trailing '/'
  return p;
}

bool inside(const fs::path& path, const fs::path& root) {
  if (path == root) return true;
  const fs::path relative = path.lexically_relative(root);
  return !relative.empty() && *relative.begin() != ".." && relative.is_relative();
}

}  // namespace

OutputRoots::OutputRoots(const std::vector<std::string>& roots) {
  for (const std::string& root : roots.empty() ? std::vector<std::string>{"."} : roots) {
    std::error_code ec;
    fs::create_directories(root.empty() ? "." : root, ec);
    fs::path resolved = ec ? fs::path() : resolvedPath(root.empty() ? "." : root, ec);
    if (ec || !fs::is_directory(resolved))
      throw std::runtime_error("--output-root " + root + ": not a directory that can be made" +
                               (ec ? ": " + ec.message() : std::string()));
    roots_.push_back(resolved);
  }
}

bool OutputRoots::contains(const fs::path& path) const {
  for (const fs::path& root : roots_)
    if (inside(path, root)) return true;
  return false;
}

std::string OutputRoots::describe() const {
  std::string text;
  for (const fs::path& root : roots_) text += (text.empty() ? "" : ", ") + root.string();
  return text;
}

std::string OutputRoots::resolve(const std::string& path, const std::string& what, std::string& resolved) const {
  if (roots_.empty()) return what + " " + path + ": the coordinator has no output root";
  const fs::path given = path.empty() ? fs::path(".") : fs::path(path);
  std::error_code ec;
  const fs::path full = resolvedPath(given.is_relative() ? roots_.front() / given : given, ec);
  if (ec) return what + " " + path + ": cannot be resolved: " + ec.message();
  if (!contains(full))
    return what + " " + path + (full.string() == path ? "" : " (" + full.string() + ")") +
           " is outside the coordinator's output roots (" + describe() +
           "): name a path inside one, or a relative path (inside " + roots_.front().string() + ")";
  resolved = full.string();
  return {};
}

}  // namespace ribfarm::server
