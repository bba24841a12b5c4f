#pragma once
// A write to local storage that failed (disk full, quota, I/O error, read-only file system),
// as opposed to bad input. A farm process answers it by pausing the work that needs the
// storage instead of ending or failing the job: nothing is wrong with the job, and it can go
// on once space is back.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace ribfarm::farm {

class StorageFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Why `dir` cannot take a file of `bytes` bytes now ("DIR: No space left on device"), found by
// writing and removing a probe file there; nullopt when it can. Used after a library (an
// image writer) reported a failure without its errno, to tell a full disk from bad input.
std::optional<std::string> storageProblem(const std::string& dir, size_t bytes);

}  // namespace ribfarm::farm
