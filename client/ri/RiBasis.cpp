#include "client/ri/RiBasis.h"

#include <algorithm>
#include <utility>

extern "C" {

// RISpec 3.2, section 5.2 (RiBasis).
RtBasis RiBezierBasis = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
RtBasis RiBSplineBasis = {{-1.f / 6, 3.f / 6, -3.f / 6, 1.f / 6},
                          {3.f / 6, -6.f / 6, 3.f / 6, 0},
                          {-3.f / 6, 0, 3.f / 6, 0},
                          {1.f / 6, 4.f / 6, 1.f / 6, 0}};
RtBasis RiCatmullRomBasis = {{-1.f / 2, 3.f / 2, -3.f / 2, 1.f / 2},
                             {2.f / 2, -5.f / 2, 4.f / 2, -1.f / 2},
                             {-1.f / 2, 0, 1.f / 2, 0},
                             {0, 2.f / 2, 0, 0}};
RtBasis RiHermiteBasis = {{2, 1, -2, 1}, {-3, -2, 3, -1}, {0, 1, 0, 0}, {1, 0, 0, 0}};
RtBasis RiPowerBasis = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

}  // extern "C"

namespace ribfarm::ri {

std::optional<std::string_view> standardBasisName(const RtBasis m) {
  const std::pair<const RtBasis*, std::string_view> standard[] = {
      {&RiBezierBasis, "bezier"},   {&RiBSplineBasis, "b-spline"}, {&RiCatmullRomBasis, "catmull-rom"},
      {&RiHermiteBasis, "hermite"}, {&RiPowerBasis, "power"},
  };
  for (const auto& [basis, name] : standard)
    if (std::equal(&m[0][0], &m[0][0] + 16, &(*basis)[0][0])) return name;
  return std::nullopt;
}

}  // namespace ribfarm::ri
