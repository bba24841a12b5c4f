#pragma once
// Parameter lists that accumulate: Option "name" and Attribute "name" requests add to (and
// override values of) what earlier requests of the same name set.
#include <map>
#include <string>

#include "renderer/rib/Request.h"

namespace ribfarm::state {

// Option or Attribute name ("searchpath", "identifier") -> the values set under it.
using NamedParamLists = std::map<std::string, rib::ParamList>;

// Adds `from` to `into`; a parameter whose name is already there replaces the old value.
void mergeParams(rib::ParamList& into, const rib::ParamList& from);

// A shader (or imager, hider, projection) call: its name and parameter list.
struct ShaderCall {
  std::string name;
  rib::ParamList params;
  bool operator==(const ShaderCall&) const = default;
};

}  // namespace ribfarm::state
