#pragma once
// The standard basis matrices, and their RIB names for writing Basis requests.
#include <optional>
#include <string_view>

#include "client/ri/ri.h"

namespace ribfarm::ri {

// "bezier", "b-spline", "catmull-rom", "hermite" or "power" when m equals that standard
// matrix; nullopt for any other matrix, which is then written as 16 numbers.
std::optional<std::string_view> standardBasisName(const RtBasis m);

}  // namespace ribfarm::ri
