#include "server/MessageLimits.h"

#include <string>

namespace ribfarm::server {
namespace {

bool readVarint(const unsigned char*& p, const unsigned char* end, uint64_t& v) {
  v = 0;
  for (int shift = 0; shift < 64 && p < end; shift += 7) {
    const unsigned char b = *p++;
    v |= uint64_t(b & 0x7f) << shift;
    if (!(b & 0x80)) return true;
  }
  return false;
}

struct Field {
  uint64_t number = 0;
  std::string_view value;  // a length-delimited field's payload, else its value's bytes
  std::string_view whole;  // tag and value, as sent
};

// The next top-level field of `p`..`end`; false at the end or on bytes that are no field
// (groups, which ribfarm never sends, count as such).
bool nextField(const unsigned char*& p, const unsigned char* end, Field& f) {
  const unsigned char* tagStart = p;
  uint64_t tag = 0, n = 0;
  if (p >= end || !readVarint(p, end, tag) || (tag >> 3) == 0) return false;
  f.number = tag >> 3;
  const unsigned char* start = p;
  switch (tag & 7) {
    case 0:
      if (!readVarint(p, end, n)) return false;
      break;
    case 1:
      if (end - p < 8) return false;
      p += 8;
      break;
    case 5:
      if (end - p < 4) return false;
      p += 4;
      break;
    case 2:
      if (!readVarint(p, end, n) || n > uint64_t(end - p)) return false;
      start = p;
      p += n;
      break;
    default: return false;
  }
  f.value = std::string_view(reinterpret_cast<const char*>(start), size_t(p - start));
  f.whole = std::string_view(reinterpret_cast<const char*>(tagStart), size_t(p - tagStart));
  return true;
}

const unsigned char* bytesOf(std::string_view s) { return reinterpret_cast<const unsigned char*>(s.data()); }

bool isBody(uint64_t number) {
  return ribfarm::v1::Envelope::GetDescriptor()->FindFieldByNumber(int(number)) != nullptr && number != 1;
}

}  // namespace

int envelopeBody(std::string_view bytes) {
  const unsigned char *p = bytesOf(bytes), *end = p + bytes.size();
  int body = 0;
  Field f;
  while (p < end) {
    if (!nextField(p, end, f)) return -1;
    if (isBody(f.number)) body = int(f.number);
  }
  return body;
}

std::optional<ribfarm::v1::TaskResult> resultHead(std::string_view bytes, size_t maxField) {
  const unsigned char *p = bytesOf(bytes), *end = p + bytes.size();
  std::optional<std::string_view> result;
  Field f;
  while (p < end && nextField(p, end, f))
    if (f.number == ribfarm::v1::Envelope::kResultFieldNumber) result = f.value;
  if (!result) return std::nullopt;
  std::string small;
  p = bytesOf(*result);
  end = p + result->size();
  while (p < end && nextField(p, end, f))
    if (f.number != ribfarm::v1::TaskResult::kTileFieldNumber && f.value.size() <= maxField) small.append(f.whole);
  ribfarm::v1::TaskResult head;
  if (!head.ParseFromString(small)) return std::nullopt;
  return head;
}

uint64_t resultBytesFor(uint64_t pixels) {
  const uint64_t planes = pixels * kResultBytesPerPixel;
  return planes + planes / 128 + kSmallMessageBytes;
}

}  // namespace ribfarm::server
