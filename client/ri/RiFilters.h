#pragma once
// The standard pixel filters, and their RIB names for PixelFilter and the texture utilities.
#include <optional>
#include <string_view>

#include "client/ri/ri.h"

namespace ribfarm::ri {

// "gaussian", "box", "triangle", "catmull-rom" or "sinc"; nullopt for a filter function of
// the program's own, which RIB cannot carry.
std::optional<std::string_view> standardFilterName(RtFilterFunc f);

}  // namespace ribfarm::ri
