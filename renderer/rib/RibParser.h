#pragma once
// Turns a byte stream of (uncompressed) RIB, ASCII and binary mixed, into requests: a
// RibLexer cutting it into tokens for a RequestAssembler. Push driven: feed() takes chunks of
// any size and emits every request as soon as it is known to be complete; only the unfinished
// token and request are held in memory.
#include <cstdint>
#include <string>

#include "renderer/rib/Declaration.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/ReaderLimits.h"
#include "renderer/rib/RequestAssembler.h"
#include "renderer/rib/RequestHandler.h"
#include "renderer/rib/RibLexer.h"

namespace ribfarm::rib {

class RibParser {
 public:
  RibParser(RequestHandler& handler, const DiagnosticSink& sink, const ReaderLimits& limits,
            DeclarationTable& declarations, std::string sourceName)
      : assembler_(handler, sink, limits, declarations, lexer_), lexer_(assembler_, limits, std::move(sourceName)) {}

  void feed(const char* data, size_t size) { lexer_.feed(data, size); }
  // End of stream: completes the last request and reports anything left unterminated.
  void finish();
  // Stops emitting requests (ErrorHandler "abort", or a stream that cannot be resynchronised).
  void stop() { lexer_.stop(); }
  bool stopped() const { return lexer_.stopped(); }
  size_t errorCount() const { return assembler_.errorCount(); }
  int64_t bytesConsumed() const { return lexer_.bytesConsumed(); }
  // Reports a diagnostic at the current position (used by the reader for gzip errors).
  void report(ErrorCode code, Severity severity, std::string message) {
    assembler_.report(code, severity, std::move(message));
  }

 private:
  // The assembler only keeps a reference to the lexer, which it reads once tokens come.
  RequestAssembler assembler_;
  RibLexer lexer_;
};

}  // namespace ribfarm::rib
