#pragma once
// Typed lookups of a shader instance's parameters (the RIB parameter list it was bound
// with), with the shader's defaults for anything not given.
#include <string_view>

#include "Request.h"
#include "Vector.h"

namespace ribfarm::render {

class ShaderParams {
 public:
  explicit ShaderParams(const rib::ParamList& params) : params_(params) {}

  float number(std::string_view name, float fallback) const {
    const rib::Parameter* p = find(name);
    if (p && p->floats() && !p->floats()->empty()) return (*p->floats())[0];
    if (p && p->ints() && !p->ints()->empty()) return float((*p->ints())[0]);
    return fallback;
  }
  // Colours, points and vectors: three floats.
  Vec3f triple(std::string_view name, Vec3f fallback) const {
    const rib::Parameter* p = find(name);
    if (!p || !p->floats() || p->floats()->size() < 3) return fallback;
    const auto& v = *p->floats();
    return {v[0], v[1], v[2]};
  }

 private:
  const rib::Parameter* find(std::string_view name) const {
    for (const auto& p : params_)
      if (p.name == name) return &p;
    return nullptr;
  }
  const rib::ParamList& params_;
};

}  // namespace ribfarm::render
