#pragma once
// Decodes binary RIB tokens (RISpec 3.2 appendix C) into the same tokens ASCII RIB gives,
// keeping the requests and strings a stream defines for itself.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>

#include "renderer/rib/ReaderLimits.h"
#include "renderer/rib/TokenSink.h"

namespace ribfarm::rib {

class BinaryRibDecoder {
 public:
  BinaryRibDecoder(TokenSink& tokens, const ReaderLimits& limits) : tokens_(tokens), limits_(limits) {}

  // Decodes the token at p (first byte 0200 or above). Returns the byte after it, or nullptr
  // when [p, end) does not hold all of it yet.
  const char* decode(const char* p, const char* end);
  // A length past the limits was reported: the rest of the stream cannot be read.
  bool lost() const { return lost_; }
  // Every string token, ASCII ones too, passes here: right after a define code it names that
  // code or id instead of being a token. False when it is a token.
  bool defines(std::string_view text) {
    if (pendingRequestCode_ < 0 && pendingStringId_ < 0) return false;
    define(text);
    return true;
  }
  // End of stream: reports a definition still waiting for its string.
  void finish();

 private:
  const unsigned char* decodeIntegerRun(const unsigned char* u, const unsigned char* end);
  const unsigned char* decodeNumber(const unsigned char* u, size_t avail);
  const unsigned char* decodeString(const unsigned char* u, size_t avail);
  const unsigned char* decodeFloatArray(const unsigned char* u, size_t avail);
  const unsigned char* decodeRequest(const unsigned char* u, size_t avail);
  const unsigned char* decodeDefinition(const unsigned char* u, size_t avail);
  const unsigned char* decodeStringReference(const unsigned char* u, size_t avail);
  void define(std::string_view text);
  void string(std::string_view text);
  // Reports a length past a limit; nothing after it can be found.
  const unsigned char* lose(std::string message, const unsigned char* end);

  TokenSink& tokens_;
  const ReaderLimits& limits_;
  std::array<std::string, 256> definedRequests_;
  std::unordered_map<uint32_t, std::string> definedStrings_;
  int pendingRequestCode_ = -1;   // 0246 seen: the next string names this code
  int64_t pendingStringId_ = -1;  // 0315 or 0316 seen: the next string defines this id
  bool lost_ = false;
};

}  // namespace ribfarm::rib
