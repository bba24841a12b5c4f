// Fuzz target for the RIB reader: any bytes, fed in chunks whose size the input chooses, must
// neither crash nor trip a sanitizer, and what was read must write and read back unchanged.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "renderer/rib/RibReader.h"
#include "renderer/rib/RibWriter.h"
#include "renderer/rib/Validator.h"

namespace rib = ribfarm::rib;

namespace {

struct Collector : rib::RequestHandler {
  std::vector<rib::Request> requests;
  void request(const rib::Request& r) override { requests.push_back(r); }
};

std::string write(const std::vector<rib::Request>& requests, rib::RibEncoding encoding) {
  std::string out;
  rib::RibWriter w([&](const char* d, size_t n) { out.append(d, n); return true; }, {encoding, false, false});
  for (const auto& r : requests) w.request(r);
  w.close();
  return out;
}

std::vector<rib::Request> read(const std::string& bytes, rib::ReaderLimits limits) {
  Collector c;
  rib::RibReader reader(c, nullptr, {limits, "fuzz"});
  reader.feed(bytes.data(), bytes.size());
  reader.finish();
  return std::move(c.requests);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Small limits keep each run fast and exercise the limit paths.
  rib::ReaderLimits limits;
  limits.maxArrayElements = 1 << 16;
  limits.maxStringBytes = 1 << 16;
  limits.maxRequestBytes = 1 << 22;
  size_t chunk = size ? size_t(data[0] % 17) + 1 : 1;

  Collector c;
  rib::Validator validator(nullptr, limits);
  struct Both : rib::RequestHandler {
    Collector& c;
    rib::Validator& v;
    Both(Collector& cc, rib::Validator& vv) : c(cc), v(vv) {}
    void request(const rib::Request& r) override {
      c.request(r);
      v.request(r);
    }
  } both(c, validator);
  rib::RibReader reader(both, nullptr, {limits, "fuzz"});
  for (size_t at = 0; at < size; at += chunk) reader.feed(data + at, std::min(chunk, size - at));
  reader.finish();

  // Writing is a fixed point after one round: parse(write(R)) writes the same bytes again.
  for (auto encoding : {rib::RibEncoding::Ascii, rib::RibEncoding::Binary}) {
    std::string once = write(c.requests, encoding);
    std::string twice = write(read(once, limits), encoding);
    if (once != twice) std::abort();
  }
  return 0;
}
