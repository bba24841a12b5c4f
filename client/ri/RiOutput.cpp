#include "client/ri/RiOutput.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "client/ri/CoordinatorSocket.h"
#include "client/ri/RiError.h"

namespace ribfarm::ri {

RibOutput::RibOutput(const std::string& name, bool gzip) {
  bool toStdout = name.empty() || name == "-";
  if (toStdout) {
    file_ = stdout;
  } else if (name.starts_with(kCoordinatorScheme)) {
    int fd = connectToCoordinator(name);
    file_ = fdopen(fd, "wb");
    if (!file_) {
      ::close(fd);
      throw RiError(RIE_SYSTEM, RIE_SEVERE, "\"" + name + "\": " + std::strerror(errno));
    }
    ownsFile_ = toCoordinator_ = true;
  } else {
    file_ = std::fopen(name.c_str(), "wb");
    if (!file_) throw RiError(RIE_NOFILE, RIE_SEVERE, "cannot open \"" + name + "\": " + std::strerror(errno));
    ownsFile_ = true;
  }
  if (!gzip) return;
  // gzip writes to the descriptor itself: push out what stdio holds first, and give zlib a
  // descriptor of its own so that closing it leaves standard output open.
  std::fflush(file_);
  int fd = dup(fileno(file_));
  gz_ = fd >= 0 ? gzdopen(fd, "wb") : nullptr;
  if (!gz_) {
    if (fd >= 0) ::close(fd);
    close();
    throw RiError(RIE_SYSTEM, RIE_SEVERE, "cannot start gzip compression of \"" + (toStdout ? std::string("-") : name) + "\"");
  }
}

RibOutput::~RibOutput() { close(); }

bool RibOutput::write(const char* data, size_t size) {
  if (failed_ || size == 0) return !failed_;
  if (!gz_) {
    failed_ = std::fwrite(data, 1, size, file_) != size;
    return !failed_;
  }
  constexpr size_t kChunk = size_t(1) << 30;  // gzwrite takes an unsigned length
  for (size_t at = 0; at < size && !failed_; at += kChunk) {
    unsigned n = unsigned(std::min(kChunk, size - at));
    failed_ = gzwrite(gz_, data + at, n) != int(n);
  }
  return !failed_;
}

rib::ByteSink RibOutput::sink() {
  return [this](const char* data, size_t size) { return write(data, size); };
}

bool RibOutput::flush() {
  if (gz_ && gzflush(gz_, Z_SYNC_FLUSH) != Z_OK) failed_ = true;
  if (file_ && std::fflush(file_) != 0) failed_ = true;
  return !failed_;
}

bool RibOutput::close() {
  if (gz_) {
    if (gzclose(gz_) != Z_OK) failed_ = true;
    gz_ = nullptr;
  }
  if (file_) {
    if (std::fflush(file_) != 0) failed_ = true;
    if (toCoordinator_ && !failed_) {
      std::string answer = coordinatorAnswer(fileno(file_));
      if (answer.find(" submitted") == std::string::npos) {
        failed_ = true;
        refusal_ = "the coordinator did not take the RIB: " + (answer.empty() ? std::string("no answer") : answer);
      }
    }
    if (ownsFile_ && std::fclose(file_) != 0) failed_ = true;
    file_ = nullptr;
  }
  return !failed_;
}

}  // namespace ribfarm::ri
