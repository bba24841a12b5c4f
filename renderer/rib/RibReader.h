#pragma once
// The public entry point for reading RIB: ASCII, binary or gzip-compressed, detected from
// the bytes themselves, from a file, a file descriptor (pipe, socket) or chunks pushed in.
#include <functional>
#include <memory>
#include <string>

#include "renderer/rib/Declaration.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/ReaderLimits.h"
#include "renderer/rib/RequestHandler.h"

namespace ribfarm::rib {

struct ReaderOptions {
  ReaderLimits limits;
  std::string sourceName;  // used in diagnostics; readFile() sets it to the path
};

// Prints each diagnostic as "FILE:LINE: REQUEST: message" on standard error.
void printDiagnostic(const Diagnostic& d);

class RibReader {
 public:
  explicit RibReader(RequestHandler& handler, DiagnosticSink sink = printDiagnostic, ReaderOptions options = {});
  ~RibReader();
  RibReader(const RibReader&) = delete;
  RibReader& operator=(const RibReader&) = delete;

  // Pushes the next bytes of the stream; requests are delivered as they complete.
  void feed(const void* data, size_t size);
  // End of stream. Returns true when no error was reported.
  bool finish();

  // Reads a whole file (or "-" for standard input) in fixed-size chunks.
  bool readFile(const std::string& path);
  // Reads until end of file from a descriptor the caller owns.
  bool readFd(int fd);

  // Stops delivering requests; the rest of the stream is ignored.
  void stop();
  bool stopped() const;
  size_t errorCount() const;
  int64_t bytesRead() const { return compressedBytes_; }
  int64_t bytesDecoded() const { return decodedBytes_; }  // after gzip, what the parser was given
  DeclarationTable& declarations() { return decls_; }
  const ReaderOptions& options() const { return options_; }

 private:
  class Inflater;
  void feedDecoded(const char* data, size_t size);

  RequestHandler& handler_;
  DiagnosticSink sink_;
  ReaderOptions options_;
  DeclarationTable decls_;
  std::unique_ptr<class RibParser> parser_;
  std::unique_ptr<Inflater> inflater_;
  enum class Encoding { Unknown, Plain, Gzip } encoding_ = Encoding::Unknown;
  std::string sniff_;  // first byte, kept until the second tells whether this is gzip
  int64_t compressedBytes_ = 0;
  int64_t decodedBytes_ = 0;
};

}  // namespace ribfarm::rib
