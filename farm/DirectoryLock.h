#pragma once
// An exclusive lock on a directory for as long as the object lives: flock(2) on DIR/lock,
// a file holding the holder's pid. The kernel drops the lock when its holder dies, however
// it dies, so a lock is never left stale; what the lock file says is only for messages.
#include <memory>
#include <string>

namespace ribfarm::farm {

class DirectoryLock {
 public:
  // Locks `dir` (made if missing). Throws std::runtime_error when another process holds it,
  // naming that process's pid, or when the lock file cannot be made.
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  // The lock of a directory whose lock file exists and no process holds: its owner is
  // dead. nullptr when it is held or has no lock file.
  static std::unique_ptr<DirectoryLock> ifAbandoned(const std::string& dir);

 private:
  explicit DirectoryLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace ribfarm::farm
