#pragma once
// Where ReadArchive (and DelayedReadArchive) find their files: Option "searchpath"
// "archive" is a colon-separated list in which '&' stands for the previous value of the
// path and '@' for the default, which is the directory of the file being read, then the
// current directory. A relative name is tried against the including file's directory first.
#include <map>
#include <optional>
#include <string>

namespace ribfarm::state {

class SearchPaths {
 public:
  // Sets a search path ("archive", "shader", "texture", ...), expanding '&' to its value so far.
  void set(const std::string& category, const std::string& value);
  // The path as set, '&' expanded and '@' kept; "@" when never set.
  std::string get(const std::string& category) const;

 private:
  std::map<std::string, std::string> paths_;
};

// The file a name refers to, or nullopt when no candidate exists. `includingFile` is the
// file the request was read from (empty or "<stdin>" for a stream). Tried in order: next to
// the including file, then each search-path entry (a relative entry first next to the
// including file, then from the working directory; "@" is the including file's directory).
std::optional<std::string> resolveArchive(const std::string& name, const std::string& includingFile,
                                          const std::string& searchPath);

}  // namespace ribfarm::state
