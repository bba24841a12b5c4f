#include "renderer/rib/RibWriter.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>

namespace ribfarm::rib {
namespace {

constexpr size_t kFlushAt = 256 * 1024;

}  // namespace

ByteSink fileSink(std::FILE* f) {
  return [f](const char* data, size_t size) { return std::fwrite(data, 1, size, f) == size && !std::ferror(f); };
}

class RibWriter::Deflater {
 public:
  Deflater() {
    std::memset(&z_, 0, sizeof z_);
    ok = deflateInit2(&z_, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK;
  }
  ~Deflater() { deflateEnd(&z_); }
  template <class Out>
  bool push(const char* data, size_t size, int flush, Out&& out) {
    z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
    z_.avail_in = uInt(size);
    do {
      z_.next_out = reinterpret_cast<Bytef*>(buf_);
      z_.avail_out = sizeof buf_;
      int rc = deflate(&z_, flush);
      if (rc == Z_STREAM_ERROR) return false;
      size_t n = sizeof buf_ - z_.avail_out;
      if (n && !out(buf_, n)) return false;
    } while (z_.avail_out == 0 || z_.avail_in > 0);
    return true;
  }
  bool ok = false;

 private:
  z_stream z_;
  char buf_[64 * 1024];
};

RibWriter::RibWriter(ByteSink sink, WriterOptions options) : sink_(std::move(sink)), options_(options) {
  if (options_.gzip) {
    deflater_ = std::make_unique<Deflater>();
    if (!deflater_->ok) failed_ = true;
  }
}

RibWriter::~RibWriter() { close(); }

bool RibWriter::emit(const char* data, size_t size, bool finish) {
  if (failed_) return false;
  bool ok = deflater_ ? deflater_->push(data, size, finish ? Z_FINISH : Z_NO_FLUSH, sink_) : (size == 0 || sink_(data, size));
  if (!ok) failed_ = true;
  return ok;
}

void RibWriter::put(const char* data, size_t size) {
  buf_.append(data, size);
  if (buf_.size() >= kFlushAt) {
    emit(buf_.data(), buf_.size(), false);
    buf_.clear();
  }
}

bool RibWriter::flush() {
  if (closed_) return !failed_;
  emit(buf_.data(), buf_.size(), false);
  buf_.clear();
  if (deflater_ && !failed_ && !deflater_->push(nullptr, 0, Z_SYNC_FLUSH, sink_)) failed_ = true;
  return !failed_;
}

bool RibWriter::close() {
  if (closed_) return !failed_;
  emit(buf_.data(), buf_.size(), deflater_ != nullptr);
  buf_.clear();
  closed_ = true;
  return !failed_;
}

void RibWriter::request(const Request& r) {
  if (closed_ || failed_) return;
  if (options_.encoding == RibEncoding::Ascii) writeAscii(r);
  else writeBinary(r);
}

void RibWriter::comment(std::string_view text, bool structure, const SourceLocation&) {
  if (closed_ || failed_) return;
  put(structure ? "##" : "#");
  put(text);
  put("\n");
}

// --- ASCII ---------------------------------------------------------------------------------

void RibWriter::asciiFloat(float v) {
  if (std::isnan(v)) v = 0;  // not representable in RIB
  if (std::isinf(v)) {
    put(v > 0 ? "1e999" : "-1e999");  // reads back as infinity
    return;
  }
  char tmp[32];
  auto [end, ec] = std::to_chars(tmp, tmp + sizeof tmp, v);
  put(tmp, size_t(end - tmp));
}

void RibWriter::asciiInt(int64_t v) {
  char tmp[24];
  auto [end, ec] = std::to_chars(tmp, tmp + sizeof tmp, v);
  put(tmp, size_t(end - tmp));
}

void RibWriter::asciiString(std::string_view s) {
  put("\"");
  size_t start = 0;
  for (size_t k = 0; k < s.size(); ++k) {
    unsigned char c = static_cast<unsigned char>(s[k]);
    const char* esc = nullptr;
    char oct[5];
    if (c == '"') esc = "\\\"";
    else if (c == '\\') esc = "\\\\";
    else if (c == '\n') esc = "\\n";
    else if (c == '\t') esc = "\\t";
    else if (c == '\r') esc = "\\r";
    else if (c < 0x20 || c == 0x7f) {
      oct[0] = '\\';
      oct[1] = char('0' + ((c >> 6) & 7));
      oct[2] = char('0' + ((c >> 3) & 7));
      oct[3] = char('0' + (c & 7));
      oct[4] = 0;
      esc = oct;
    }
    if (esc) {
      put(s.data() + start, k - start);
      put(esc);
      start = k + 1;
    }
  }
  put(s.data() + start, s.size() - start);
  put("\"");
}

template <class T, class F>
void RibWriter::asciiArray(const std::vector<T>& v, F&& each) {
  put("[");
  for (size_t k = 0; k < v.size(); ++k) {
    if (k) put(" ");
    each(v[k]);
  }
  put("]");
}

void RibWriter::writeAscii(const Request& r) {
  if (closesBlock(r.id) && depth_ > 0) --depth_;
  // Indented up to a depth: deeper blocks line up with it, so text grows linearly with
  // nesting, not with its square.
  constexpr int kDeepestIndent = 16;
  if (options_.indent)
    for (int k = 0; k < std::min(depth_, kDeepestIndent); ++k) put("  ");
  if (opensBlock(r.id)) ++depth_;
  put(r.name());
  auto f = [this](float x) { asciiFloat(x); };
  auto i = [this](int32_t x) { asciiInt(x); };
  auto s = [this](const std::string& x) { asciiString(x); };
  for (const Arg& a : r.args) {
    put(" ");
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, float>) f(v);
          else if constexpr (std::is_same_v<T, int32_t>) i(v);
          else if constexpr (std::is_same_v<T, std::string>) s(v);
          else if constexpr (std::is_same_v<T, FloatArray>) asciiArray(v, f);
          else if constexpr (std::is_same_v<T, IntArray>) asciiArray(v, i);
          else asciiArray(v, s);
        },
        a);
  }
  for (const Parameter& p : r.params) {
    put(" ");
    asciiString(p.token);
    put(" ");
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, FloatArray>) asciiArray(v, f);
          else if constexpr (std::is_same_v<T, IntArray>) asciiArray(v, i);
          else asciiArray(v, s);
        },
        p.value);
  }
  put("\n");
}

// --- binary --------------------------------------------------------------------------------

void RibWriter::binaryRaw(uint64_t v, int bytes) {
  char tmp[8];
  for (int k = 0; k < bytes; ++k) tmp[k] = char((v >> (8 * (bytes - 1 - k))) & 0xff);
  put(tmp, size_t(bytes));
}

void RibWriter::binaryFloat(float v) {
  putByte(0244);
  binaryRaw(std::bit_cast<uint32_t>(v), 4);
}

void RibWriter::binaryInt(int64_t v, bool inIndexArray) {
  int bytes = 4;
  if (inIndexArray && v < 0) bytes = 4;  // readers take short negatives there as unsigned
  else if (v >= -128 && v <= 127) bytes = 1;
  else if (v >= -32768 && v <= 32767) bytes = 2;
  else if (v >= -8388608 && v <= 8388607) bytes = 3;
  putByte(static_cast<unsigned char>(0200 + bytes - 1));
  binaryRaw(uint64_t(v), bytes);
}

void RibWriter::binaryString(std::string_view s) {
  if (s.size() < 16) {
    putByte(static_cast<unsigned char>(0220 + s.size()));
  } else {
    int lb = s.size() < (1u << 8) ? 1 : s.size() < (1u << 16) ? 2 : s.size() < (1u << 24) ? 3 : 4;
    putByte(static_cast<unsigned char>(0240 + lb - 1));
    binaryRaw(s.size(), lb);
  }
  put(s);
}

void RibWriter::binaryToken(std::string_view s) {
  auto it = tokenIds_.find(std::string(s));
  if (it == tokenIds_.end()) {
    if (tokenIds_.size() >= 65536) {
      binaryString(s);
      return;
    }
    auto id = uint32_t(tokenIds_.size());
    tokenIds_.emplace(std::string(s), id);
    putByte(id < 256 ? 0315 : 0316);
    binaryRaw(id, id < 256 ? 1 : 2);
    binaryString(s);
    it = tokenIds_.find(std::string(s));
  }
  uint32_t id = it->second;
  putByte(id < 256 ? 0317 : 0320);
  binaryRaw(id, id < 256 ? 1 : 2);
}

void RibWriter::binaryFloats(const FloatArray& v) {
  int lb = v.size() < (1u << 8) ? 1 : v.size() < (1u << 16) ? 2 : v.size() < (1u << 24) ? 3 : 4;
  putByte(static_cast<unsigned char>(0310 + lb - 1));
  binaryRaw(v.size(), lb);
  size_t at = buf_.size();
  buf_.resize(at + 4 * v.size());
  char* out = buf_.data() + at;
  for (float x : v) {
    uint32_t u = std::bit_cast<uint32_t>(x);
    out[0] = char(u >> 24);
    out[1] = char(u >> 16);
    out[2] = char(u >> 8);
    out[3] = char(u);
    out += 4;
  }
  put("", 0);  // flush if the buffer is now large
}

void RibWriter::writeBinary(const Request& r) {
  auto code = static_cast<unsigned char>(r.id);
  if (!requestDefined_[code]) {
    putByte(0246);
    putByte(code);
    binaryString(r.name());
    requestDefined_[code] = true;
  }
  putByte(0314);
  putByte(code);
  auto ints = [this](const IntArray& v, bool positional) {
    put("[");
    for (int32_t x : v) binaryInt(x, positional);
    put("]");
  };
  auto strings = [this](const StringArray& v) {
    put("[");
    for (const auto& x : v) binaryString(x);
    put("]");
  };
  for (const Arg& a : r.args) {
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, float>) binaryFloat(v);
          else if constexpr (std::is_same_v<T, int32_t>) binaryInt(v);
          else if constexpr (std::is_same_v<T, std::string>) binaryString(v);
          else if constexpr (std::is_same_v<T, FloatArray>) binaryFloats(v);
          else if constexpr (std::is_same_v<T, IntArray>) ints(v, true);
          else strings(v);
        },
        a);
  }
  for (const Parameter& p : r.params) {
    binaryToken(p.token);
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, FloatArray>) binaryFloats(v);
          else if constexpr (std::is_same_v<T, IntArray>) ints(v, false);
          else strings(v);
        },
        p.value);
  }
}

}  // namespace ribfarm::rib
