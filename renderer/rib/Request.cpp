#include "Request.h"

namespace ribfarm::rib {

size_t Parameter::size() const {
  return std::visit([](const auto& v) { return v.size(); }, value);
}

const Parameter* Request::param(std::string_view name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace ribfarm::rib
