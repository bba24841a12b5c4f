#pragma once
// Writes requests as RIB: ASCII (indented, floats in shortest round-trip form) or binary
// (RISpec 3.2 appendix C), optionally gzip-compressed. Implements RequestHandler, so a reader
// piped into a writer converts between encodings (ribtool cat).
#include <array>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>

#include "renderer/rib/RequestHandler.h"

namespace ribfarm::rib {

enum class RibEncoding { Ascii, Binary };

struct WriterOptions {
  RibEncoding encoding = RibEncoding::Ascii;
  bool gzip = false;
  bool indent = true;  // ASCII: two spaces per open block
};

// Receives the encoded bytes. Returns false when they could not be written (disk full, closed
// socket); the writer then stops and reports failed().
using ByteSink = std::function<bool(const char* data, size_t size)>;

ByteSink fileSink(std::FILE* f);

class RibWriter : public RequestHandler {
 public:
  RibWriter(ByteSink sink, WriterOptions options = {});
  ~RibWriter() override;
  RibWriter(const RibWriter&) = delete;
  RibWriter& operator=(const RibWriter&) = delete;

  void request(const Request& r) override;
  void comment(std::string_view text, bool structure, const SourceLocation&) override;

  // Pushes buffered bytes through (and, with gzip, a sync point) so a reader on the other end
  // of a pipe or socket sees every request written so far.
  bool flush();
  // Ends the stream (gzip trailer). Called by the destructor if not called before.
  bool close();
  bool failed() const { return failed_; }

 private:
  class Deflater;
  void put(const char* data, size_t size);
  void put(std::string_view s) { put(s.data(), s.size()); }
  void putByte(unsigned char c) { put(reinterpret_cast<const char*>(&c), 1); }
  bool emit(const char* data, size_t size, bool finish);

  void writeAscii(const Request& r);
  void asciiFloat(float v);
  void asciiInt(int64_t v);
  void asciiString(std::string_view s);
  template <class T, class F>
  void asciiArray(const std::vector<T>& v, F&& each);

  void writeBinary(const Request& r);
  void binaryFloat(float v);
  void binaryInt(int64_t v, bool inIndexArray = false);
  void binaryString(std::string_view s);
  void binaryToken(std::string_view s);  // a string likely to repeat: defined once, then by id
  void binaryFloats(const FloatArray& v);
  void binaryRaw(uint64_t v, int bytes);

  ByteSink sink_;
  WriterOptions options_;
  std::string buf_;
  std::unique_ptr<Deflater> deflater_;
  bool failed_ = false;
  bool closed_ = false;
  int depth_ = 0;
  std::array<bool, 256> requestDefined_{};
  std::unordered_map<std::string, uint32_t> tokenIds_;
};

}  // namespace ribfarm::rib
