#include "farm/StorageFault.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace ribfarm::farm {

std::optional<std::string> storageProblem(const std::string& dir, size_t bytes) {
  const std::string probe = (dir.empty() ? std::string(".") : dir) + "/.ribfarm-space-probe-" + std::to_string(getpid());
  int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return dir + ": " + std::strerror(errno);
  // Real writes, not posix_fallocate: some file systems emulate it, and a quota or a full
  // disk shows up on write(2) and fsync(2) either way.
  std::vector<char> zeros(size_t(1) << 16, 0);
  std::optional<std::string> problem;
  for (size_t left = bytes; left > 0 && !problem;) {
    ssize_t n = write(fd, zeros.data(), std::min(left, zeros.size()));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) problem = dir + ": " + std::strerror(n < 0 ? errno : ENOSPC);
    else left -= size_t(n);
  }
  if (!problem && fsync(fd) != 0) problem = dir + ": " + std::strerror(errno);
  close(fd);
  unlink(probe.c_str());
  return problem;
}

}  // namespace ribfarm::farm
