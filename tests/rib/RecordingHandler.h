#pragma once
// Test helpers: a handler that keeps every request and comment, and one-call parsing of text.
#include <zlib.h>

#include <string>
#include <vector>

#include "renderer/rib/RibReader.h"

namespace ribfarm::rib::testing {

struct RecordingHandler : RequestHandler {
  std::vector<Request> requests;
  std::vector<std::pair<std::string, bool>> comments;
  void request(const Request& r) override { requests.push_back(r); }
  void comment(std::string_view text, bool structure, const SourceLocation&) override {
    comments.emplace_back(std::string(text), structure);
  }
};

struct Parsed {
  std::vector<Request> requests;
  std::vector<std::pair<std::string, bool>> comments;
  std::vector<Diagnostic> diagnostics;
  bool ok = false;

  // Diagnostics formatted as "FILE:LINE: REQUEST: message", one per element.
  std::vector<std::string> messages() const {
    std::vector<std::string> m;
    for (const auto& d : diagnostics) m.push_back(d.format());
    return m;
  }
};

// Parses `bytes` fed in chunks of `chunk` bytes (0: all at once).
inline Parsed parse(std::string_view bytes, size_t chunk = 0, std::string name = "test.rib", ReaderLimits limits = {}) {
  Parsed out;
  RecordingHandler h;
  RibReader reader(h, [&](const Diagnostic& d) { out.diagnostics.push_back(d); }, {limits, std::move(name)});
  if (chunk == 0) chunk = bytes.size() ? bytes.size() : 1;
  for (size_t at = 0; at < bytes.size(); at += chunk) reader.feed(bytes.data() + at, std::min(chunk, bytes.size() - at));
  out.ok = reader.finish();
  out.requests = std::move(h.requests);
  out.comments = std::move(h.comments);
  return out;
}

// A standard gzip stream of `plain`, made in memory with zlib (not through RibWriter), so
// tests running in parallel share no files.
inline std::string gzipBytes(std::string_view plain) {
  z_stream z{};
  deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&z, uLong(plain.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(plain.data()));
  z.avail_in = uInt(plain.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

inline std::string readFileBytes(const std::string& path) {
  std::string s;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    char buf[65536];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
  }
  return s;
}

}  // namespace ribfarm::rib::testing
