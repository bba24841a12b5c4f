#pragma once
// Cuts a byte stream of (uncompressed) RIB, ASCII and binary mixed, into tokens for a
// TokenSink. Push driven: feed() takes chunks of any size; a token cut by a chunk's end is
// held until the next feed() completes it. Keeps the stream position diagnostics name.
#include <cstdint>
#include <string>

#include "renderer/rib/BinaryRibDecoder.h"
#include "renderer/rib/ReaderLimits.h"
#include "renderer/rib/Request.h"
#include "renderer/rib/TokenSink.h"

namespace ribfarm::rib {

class RibLexer {
 public:
  RibLexer(TokenSink& tokens, const ReaderLimits& limits, std::string sourceName)
      : tokens_(tokens), limits_(limits), binary_(tokens, limits), sourceName_(std::move(sourceName)) {}

  void feed(const char* data, size_t size);
  // End of stream: hands on the last token and reports anything left unterminated.
  void finish();
  // Stops reading: nothing more reaches the sink.
  void stop() { stopped_ = true; }
  bool stopped() const { return stopped_; }
  int64_t bytesConsumed() const { return offset_; }

  // The stream position of the current token: file, line (0 once binary RIB was seen, which
  // has no lines) and byte offset. Fills `where` in place to reuse its file name's storage.
  void locate(SourceLocation& where) const;
  int64_t line() const { return line_; }
  bool sawBinary() const { return sawBinary_; }

 private:
  // Lexes whole tokens from [begin, end); returns how many bytes it consumed.
  size_t lex(const char* begin, const char* end, bool atEof);
  const char* lexNumber(const char* p, const char* end, bool atEof);
  const char* lexNumberRun(const NumberRun& run, const char* p, const char* end, bool atEof);
  const char* lexString(const char* p, const char* end, bool atEof);
  const char* lexEscapedString(const char* p, const char* q, const char* end, bool atEof);
  void comment(std::string_view text);
  void string(std::string_view text);

  TokenSink& tokens_;
  const ReaderLimits& limits_;
  BinaryRibDecoder binary_;
  std::string sourceName_;

  std::string pending_;  // bytes of an unfinished token carried to the next feed()
  int64_t offset_ = 0;   // bytes consumed before the current lex() buffer
  const char* bufBegin_ = nullptr;
  const char* tokenStart_ = nullptr;
  int64_t line_ = 1;
  bool sawBinary_ = false;
  bool stopped_ = false;
};

}  // namespace ribfarm::rib
