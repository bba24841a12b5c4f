#include "farm/DirectoryLock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace ribfarm::farm {
namespace {

std::string lockPath(const std::string& dir) { return (std::filesystem::path(dir) / "lock").string(); }

// The pid the holder wrote, or "" when the file says none.
std::string holderOf(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, n > 0 ? size_t(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

// Only messages read it: the lock holds without it, so a failed write is let be.
void writeOwnPid(int fd) {
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) != 0) return;
  [[maybe_unused]] const ssize_t written = pwrite(fd, pid.data(), pid.size(), 0);
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = lockPath(dir);
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot make the lock file: " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    const std::string holder = holderOf(fd_);
    close(fd_);
    if (why != EWOULDBLOCK) throw std::runtime_error(path + ": cannot be locked: " + std::strerror(why));
    throw std::runtime_error(dir + " is in use by another process" + (holder.empty() ? "" : " (pid " + holder + ")") +
                             ", which holds " + path);
  }
  writeOwnPid(fd_);
}

DirectoryLock::~DirectoryLock() { close(fd_); }

std::unique_ptr<DirectoryLock> DirectoryLock::ifAbandoned(const std::string& dir) {
  const int fd = open(lockPath(dir).c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return nullptr;
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    close(fd);
    return nullptr;
  }
  return std::unique_ptr<DirectoryLock>(new DirectoryLock(fd));
}

}  // namespace ribfarm::farm
