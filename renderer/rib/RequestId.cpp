#include "renderer/rib/RequestId.h"

#include <algorithm>
#include <array>
#include <utility>

namespace ribfarm::rib {
namespace {

struct RequestEntry {
  std::string_view name;
  std::string_view signature;
  RequestCategory category;
  PrimitiveFamily family;
  RequestScope scope;
  BlockRole block;
  RequestId partner;  // the other end of its block; itself when it is no block's end
  bool motion;
  std::span<const FileArgument> files;
  std::span<const ValueSet> values;
};

#include "renderer/rib/RequestTable.inc"

const RequestEntry& entry(RequestId id) { return kEntries[size_t(id)]; }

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

std::string_view requestName(RequestId id) { return entry(id).name; }
std::string_view requestSignature(RequestId id) { return entry(id).signature; }
RequestCategory requestCategory(RequestId id) { return entry(id).category; }
PrimitiveFamily primitiveFamily(RequestId id) { return entry(id).family; }
RequestScope requestScope(RequestId id) { return entry(id).scope; }
bool isPrimitive(RequestId id) { return entry(id).family != PrimitiveFamily::None; }
bool allowedInMotion(RequestId id) { return entry(id).motion; }
bool opensBlock(RequestId id) { return entry(id).block == BlockRole::Opens; }
bool closesBlock(RequestId id) { return entry(id).block == BlockRole::Closes; }
RequestId blockPartner(RequestId id) { return entry(id).partner; }
std::span<const FileArgument> fileArguments(RequestId id) { return entry(id).files; }
std::span<const ValueSet> valueSets(RequestId id) { return entry(id).values; }

std::optional<RequestId> findRequest(std::string_view name) {
  const auto& t = sortedNames();
  auto it = std::lower_bound(t.begin(), t.end(), name,
                             [](const auto& e, std::string_view n) { return e.first < n; });
  if (it == t.end() || it->first != name) return std::nullopt;
  return it->second;
}

}  // namespace ribfarm::rib
