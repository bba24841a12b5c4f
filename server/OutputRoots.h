#pragma once
// Where jobs may write: the coordinator's output roots (--output-root, repeatable). A job's
// output directory and video name a path inside one of them: a relative path lies inside the
// first root; an absolute one must lie inside a root once its ".." and symbolic links are
// resolved. With no root given, the one root is the raw RIB port's --stream-out directory
// (default: the coordinator's working directory).
#include <filesystem>
#include <string>
#include <vector>

namespace ribfarm::server {

class OutputRoots {
 public:
  OutputRoots() = default;
  // Each root is made when missing and resolved (symbolic links followed). Throws
  // std::runtime_error naming a root that cannot be made.
  explicit OutputRoots(const std::vector<std::string>& roots);

  // `path` resolved inside a root (the first root for an empty or relative path) into
  // `resolved`; or why it is refused, naming `what` ("output directory", "video").
  std::string resolve(const std::string& path, const std::string& what, std::string& resolved) const;
  // True when `path` (absolute, resolved) lies inside a root or is one.
  bool contains(const std::filesystem::path& path) const;
  const std::vector<std::filesystem::path>& roots() const { return roots_; }
  std::string describe() const;  // "/srv/a, /srv/b"

 private:
  std::vector<std::filesystem::path> roots_;
};

}  // namespace ribfarm::server
