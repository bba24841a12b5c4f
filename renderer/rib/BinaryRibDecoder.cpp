#include "renderer/rib/BinaryRibDecoder.h"

#include <bit>
#include <cstdint>

#include "renderer/rib/BigEndian.h"

namespace ribfarm::rib {

const char* BinaryRibDecoder::decode(const char* p, const char* end) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  const size_t avail = size_t(end - p);
  const unsigned code = u[0];
  if (code <= 0203)
    if (const unsigned char* run = decodeIntegerRun(u, reinterpret_cast<const unsigned char*>(end)))
      return reinterpret_cast<const char*>(run);
  const unsigned char* next = nullptr;
  if (code <= 0217 || code == 0244 || code == 0245) {
    next = decodeNumber(u, avail);
  } else if (code <= 0243) {
    next = decodeString(u, avail);
  } else if (code == 0246 || code == 0315 || code == 0316) {
    next = decodeDefinition(u, avail);
  } else if (code >= 0310 && code <= 0313) {
    next = decodeFloatArray(u, avail);
  } else if (code == 0314) {
    next = decodeRequest(u, avail);
  } else if (code == 0317 || code == 0320) {
    next = decodeStringReference(u, avail);
  } else {
    tokens_.unreadable(ErrorCode::Syntax, "reserved binary code 0" + std::to_string((code >> 6) & 7) +
                                              std::to_string((code >> 3) & 7) + std::to_string(code & 7));
    next = u + 1;
  }
  return reinterpret_cast<const char*>(next);
}

// The hot path: runs of integers inside an index array, decoded without a call per value.
// nullptr when it took none (no integer array open, or no room), leaving the token to
// decodeNumber.
const unsigned char* BinaryRibDecoder::decodeIntegerRun(const unsigned char* u, const unsigned char* end) {
  const NumberRun run = tokens_.numberRun();
  if (!run.ints) return nullptr;
  const size_t byteValues = run.byteRoom / sizeof(int32_t);
  const unsigned char* q = u;
  size_t taken = 0;
  bool overRequest = false;
  while (q < end && *q >= 0200 && *q <= 0203) {
    int l = int(*q & 3) + 1;
    if (q + 1 + l > end) break;
    uint64_t raw = readBigEndian(q + 1, l);
    int64_t v = int64_t(raw);
    // Counts and indices are never negative: a 1- or 2-byte high bit is read as unsigned there
    // (see RequestAssembler::appendNumber).
    if ((!run.positional || l > 2) && (raw & (uint64_t(1) << (8 * l - 1)))) v -= int64_t(uint64_t(1) << (8 * l));
    if (v > INT32_MAX || taken >= run.elementRoom) break;
    if (taken >= byteValues) {
      overRequest = true;
      break;
    }
    run.ints->push_back(int32_t(v));
    ++taken;
    q += 1 + l;
  }
  tokens_.numberRunDone(taken, overRequest);
  return q > u ? q : nullptr;
}

// Integers and fixed point (l+1 bytes, d of them after the binary point), float32, float64.
const unsigned char* BinaryRibDecoder::decodeNumber(const unsigned char* u, size_t avail) {
  const unsigned code = u[0];
  if (code == 0244) {
    if (avail < 5) return nullptr;
    tokens_.real(double(floatFromBigEndian(u + 1)));
    return u + 5;
  }
  if (code == 0245) {
    if (avail < 9) return nullptr;
    tokens_.real(std::bit_cast<double>(readBigEndian(u + 1, 8)));
    return u + 9;
  }
  int l = int(code & 3) + 1;
  int d = int((code >> 2) & 3);
  if (avail < size_t(1 + l)) return nullptr;
  uint64_t raw = readBigEndian(u + 1, l);
  int64_t v = int64_t(raw);
  if (raw & (uint64_t(1) << (8 * l - 1))) v -= int64_t(uint64_t(1) << (8 * l));  // sign-extend
  if (d == 0) tokens_.integer(v, l);
  else tokens_.real(double(v) / double(uint64_t(1) << (8 * d)));
  return u + 1 + l;
}

// A short string (length in the code) or a long one (length in 1..4 bytes after it).
const unsigned char* BinaryRibDecoder::decodeString(const unsigned char* u, size_t avail) {
  const unsigned code = u[0];
  if (code <= 0237) {
    size_t len = code - 0220;
    if (avail < 1 + len) return nullptr;
    string(std::string_view(reinterpret_cast<const char*>(u + 1), len));
    return u + 1 + len;
  }
  int lb = int(code - 0240) + 1;
  if (avail < size_t(1 + lb)) return nullptr;
  uint64_t len = readBigEndian(u + 1, lb);
  if (len > limits_.maxStringBytes)
    return lose("binary string of " + std::to_string(len) + " bytes exceeds the limit of " +
                    std::to_string(limits_.maxStringBytes) + "; the rest of the stream cannot be read",
                u + avail);
  if (avail < size_t(1 + lb) + len) return nullptr;
  string(std::string_view(reinterpret_cast<const char*>(u + 1 + lb), size_t(len)));
  return u + 1 + lb + len;
}

// A float array, its length in 1..4 bytes.
const unsigned char* BinaryRibDecoder::decodeFloatArray(const unsigned char* u, size_t avail) {
  int lb = int(u[0] - 0310) + 1;
  if (avail < size_t(1 + lb)) return nullptr;
  uint64_t n = readBigEndian(u + 1, lb);
  if (n > limits_.maxArrayElements)
    return lose("binary float array of " + std::to_string(n) + " elements exceeds the limit of " +
                    std::to_string(limits_.maxArrayElements) + "; the rest of the stream cannot be read",
                u + avail);
  if (avail < size_t(1 + lb) + 4 * n) return nullptr;
  if (pendingRequestCode_ >= 0 || pendingStringId_ >= 0) {
    tokens_.report(ErrorCode::Syntax, Severity::Error, "binary definition followed by a float array instead of a string");
    pendingRequestCode_ = -1;
    pendingStringId_ = -1;
  }
  tokens_.floatArray(u + 1 + lb, size_t(n));
  return u + 1 + lb + 4 * n;
}

// A request by the code 0246 defined for it.
const unsigned char* BinaryRibDecoder::decodeRequest(const unsigned char* u, size_t avail) {
  if (avail < 2) return nullptr;
  const std::string& name = definedRequests_[u[1]];
  if (name.empty())
    tokens_.undecodableRequest(ErrorCode::Syntax, "binary request code " + std::to_string(u[1]) + " used before it was defined");
  else
    tokens_.identifier(name);
  return u + 2;
}

// 0246 code: defines a request code; 0315 or 0316 id (1 or 2 bytes): defines a string id.
// The name or string follows as the next string token.
const unsigned char* BinaryRibDecoder::decodeDefinition(const unsigned char* u, size_t avail) {
  if (u[0] == 0246) {
    if (avail < 2) return nullptr;
    pendingRequestCode_ = u[1];
    return u + 2;
  }
  int w = int(u[0] - 0315) + 1;
  if (avail < size_t(1 + w)) return nullptr;
  pendingStringId_ = int64_t(readBigEndian(u + 1, w));
  return u + 1 + w;
}

// A string by the id (1 or 2 bytes) 0315 or 0316 defined for it.
const unsigned char* BinaryRibDecoder::decodeStringReference(const unsigned char* u, size_t avail) {
  int w = int(u[0] - 0317) + 1;
  if (avail < size_t(1 + w)) return nullptr;
  auto id = uint32_t(readBigEndian(u + 1, w));
  auto it = definedStrings_.find(id);
  if (it == definedStrings_.end()) {
    tokens_.unreadable(ErrorCode::Syntax, "binary string id " + std::to_string(id) + " used before it was defined");
  } else {
    std::string s = it->second;  // the string may define another one and rehash the map
    string(s);
  }
  return u + 1 + w;
}

void BinaryRibDecoder::define(std::string_view text) {
  if (pendingRequestCode_ >= 0) {
    definedRequests_[size_t(pendingRequestCode_)] = std::string(text);
    pendingRequestCode_ = -1;
  } else {
    definedStrings_[uint32_t(pendingStringId_)] = std::string(text);
    pendingStringId_ = -1;
  }
}

void BinaryRibDecoder::string(std::string_view text) {
  if (!defines(text)) tokens_.string(text);
}

const unsigned char* BinaryRibDecoder::lose(std::string message, const unsigned char* end) {
  tokens_.report(ErrorCode::Limit, Severity::Error, std::move(message));
  lost_ = true;
  return end;
}

void BinaryRibDecoder::finish() {
  if (pendingRequestCode_ >= 0 || pendingStringId_ >= 0)
    tokens_.report(ErrorCode::Syntax, Severity::Error, "binary definition cut off at end of stream");
}

}  // namespace ribfarm::rib
