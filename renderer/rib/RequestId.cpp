#include "RequestId.h"

#include <algorithm>
#include <array>
#include <utility>

namespace ribfarm::rib {
namespace {

struct Entry {
  std::string_view name;
  std::string_view signature;
};

constexpr std::array<Entry, kRequestCount> kEntries = {{
#define RIB_REQUEST(name, signature) {#name, signature},
#include "Requests.def"
#undef RIB_REQUEST
}};

// Name -> id, sorted once, looked up by binary search on every request keyword.
const auto& sortedNames() {
  static const auto table = [] {
    std::array<std::pair<std::string_view, RequestId>, kRequestCount> t{};
    for (int i = 0; i < kRequestCount; ++i) t[i] = {kEntries[i].name, RequestId(i)};
    std::sort(t.begin(), t.end());
    return t;
  }();
  return table;
}

}  // namespace

std::string_view requestName(RequestId id) { return kEntries[size_t(id)].name; }
std::string_view requestSignature(RequestId id) { return kEntries[size_t(id)].signature; }

std::optional<RequestId> findRequest(std::string_view name) {
  const auto& t = sortedNames();
  auto it = std::lower_bound(t.begin(), t.end(), name,
                             [](const auto& e, std::string_view n) { return e.first < n; });
  if (it == t.end() || it->first != name) return std::nullopt;
  return it->second;
}

}  // namespace ribfarm::rib
