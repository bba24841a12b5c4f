#include "renderer/rib/RibReader.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "renderer/rib/RibParser.h"

namespace ribfarm::rib {

void printDiagnostic(const Diagnostic& d) { std::fprintf(stderr, "%s\n", d.format().c_str()); }

// Streaming gzip decoder; concatenated gzip members are read one after another.
class RibReader::Inflater {
 public:
  Inflater() {
    std::memset(&z_, 0, sizeof z_);
    ok_ = inflateInit2(&z_, 15 + 16) == Z_OK;
  }
  ~Inflater() { inflateEnd(&z_); }

  // Decompresses `size` bytes, passing output to `out`. Returns an error text or empty.
  template <class Out>
  std::string push(const char* data, size_t size, Out&& out) {
    if (!ok_) return "cannot initialise the gzip decoder";
    z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
    z_.avail_in = uInt(size);
    while (z_.avail_in > 0) {
      if (ended_) {  // another gzip member follows
        inflateReset(&z_);
        ended_ = false;
      }
      z_.next_out = reinterpret_cast<Bytef*>(buf_);
      z_.avail_out = sizeof buf_;
      int rc = inflate(&z_, Z_NO_FLUSH);
      size_t produced = sizeof buf_ - z_.avail_out;
      if (produced) out(buf_, produced);
      if (rc == Z_STREAM_END) {
        ended_ = true;
      } else if (rc == Z_BUF_ERROR) {
        if (produced == 0) break;
      } else if (rc != Z_OK) {
        ok_ = false;
        return std::string("corrupt gzip data (") + (z_.msg ? z_.msg : "inflate failed") + ")";
      }
    }
    return {};
  }
  bool complete() const { return ended_; }

 private:
  z_stream z_;
  bool ok_ = false;
  bool ended_ = false;
  char buf_[64 * 1024];
};

RibReader::RibReader(RequestHandler& handler, DiagnosticSink sink, ReaderOptions options)
    : handler_(handler), sink_(std::move(sink)), options_(std::move(options)) {
  parser_ = std::make_unique<RibParser>(handler_, sink_, options_.limits, decls_, options_.sourceName);
}

RibReader::~RibReader() = default;

void RibReader::feedDecoded(const char* data, size_t size) {
  decodedBytes_ += int64_t(size);
  parser_->feed(data, size);
}

void RibReader::feed(const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  compressedBytes_ += int64_t(size);
  if (encoding_ == Encoding::Unknown) {
    sniff_.append(p, size);
    if (sniff_.size() < 2) return;
    encoding_ = (uint8_t(sniff_[0]) == 0x1f && uint8_t(sniff_[1]) == 0x8b) ? Encoding::Gzip : Encoding::Plain;
    if (encoding_ == Encoding::Gzip) inflater_ = std::make_unique<Inflater>();
    std::string first = std::move(sniff_);
    sniff_.clear();
    compressedBytes_ -= int64_t(first.size());
    feed(first.data(), first.size());
    return;
  }
  if (parser_->stopped()) return;
  if (encoding_ == Encoding::Plain) {
    feedDecoded(p, size);
    return;
  }
  std::string err = inflater_->push(p, size, [this](const char* d, size_t n) { feedDecoded(d, n); });
  if (!err.empty()) {
    parser_->report(ErrorCode::BadFile, Severity::Error, err);
    parser_->stop();
  }
}

bool RibReader::finish() {
  if (encoding_ == Encoding::Unknown && !sniff_.empty()) {
    encoding_ = Encoding::Plain;
    std::string first = std::move(sniff_);
    sniff_.clear();
    feedDecoded(first.data(), first.size());
  }
  if (encoding_ == Encoding::Gzip && !parser_->stopped() && !inflater_->complete()) {
    parser_->finish();
    parser_->report(ErrorCode::BadFile, Severity::Error, "truncated gzip data: the stream ends inside a compressed block");
    return false;
  }
  parser_->finish();
  return parser_->errorCount() == 0;
}

bool RibReader::readFd(int fd) {
  std::vector<char> buf(256 * 1024);
  while (!parser_->stopped()) {
    ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      parser_->report(ErrorCode::System, Severity::Error, std::string("read error: ") + std::strerror(errno));
      break;
    }
    if (n == 0) break;
    feed(buf.data(), size_t(n));
  }
  return finish();
}

bool RibReader::readFile(const std::string& path) {
  if (options_.sourceName.empty()) {
    options_.sourceName = path == "-" ? "<stdin>" : path;
    parser_ = std::make_unique<RibParser>(handler_, sink_, options_.limits, decls_, options_.sourceName);
  }
  if (path == "-") return readFd(0);
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    Diagnostic d;
    d.code = ErrorCode::NoFile;
    d.where.file = path;
    d.message = std::string("cannot open: ") + std::strerror(errno);
    if (sink_) sink_(d);
    return false;
  }
  bool ok = readFd(fd);
  ::close(fd);
  return ok;
}

void RibReader::stop() { parser_->stop(); }
bool RibReader::stopped() const { return parser_->stopped(); }
size_t RibReader::errorCount() const { return parser_->errorCount(); }

}  // namespace ribfarm::rib
