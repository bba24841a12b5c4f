#include "renderer/state/ParamLists.h"

#include <algorithm>

namespace ribfarm::state {

void mergeParams(rib::ParamList& into, const rib::ParamList& from) {
  for (const rib::Parameter& p : from) {
    auto same = std::find_if(into.begin(), into.end(), [&](const rib::Parameter& q) { return q.name == p.name; });
    if (same != into.end()) *same = p;
    else into.push_back(p);
  }
}

}  // namespace ribfarm::state
