#pragma once
// Where a context's RIB goes: standard output, a file or a coordinator's RIB port
// ("ribfarm://HOST:PORT", CoordinatorSocket.h), plain or gzip-compressed. The
// compression is done here rather than by the RibWriter because RiArchiveRecord(RI_VERBATIM)
// puts raw text between the writer's requests, and that text must be compressed with them.
#include <zlib.h>

#include <cstdio>
#include <memory>
#include <string>

#include "renderer/rib/RibWriter.h"

namespace ribfarm::ri {

class RibOutput {
 public:
  // name: "" or "-" for standard output, "ribfarm://HOST:PORT", else a file name. Throws
  // RiError when it cannot be opened.
  RibOutput(const std::string& name, bool gzip);
  ~RibOutput();
  RibOutput(const RibOutput&) = delete;
  RibOutput& operator=(const RibOutput&) = delete;

  bool write(const char* data, size_t size);
  rib::ByteSink sink();
  // Pushes what is buffered through to the file or pipe (a gzip sync point with gzip).
  bool flush();
  // Flushes and closes (standard output is flushed, not closed). False if anything failed.
  bool close();
  bool failed() const { return failed_; }
  // Why close() failed when the coordinator refused the stream: its answer.
  const std::string& refusal() const { return refusal_; }

 private:
  std::FILE* file_ = nullptr;
  gzFile gz_ = nullptr;
  bool ownsFile_ = false;
  bool failed_ = false;
  bool toCoordinator_ = false;
  std::string refusal_;
};

}  // namespace ribfarm::ri
