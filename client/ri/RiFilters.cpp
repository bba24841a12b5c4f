#include "client/ri/RiFilters.h"

#include <cmath>
#include <numbers>
#include <utility>

// The filter formulas of RISpec 3.2 appendix E, evaluated in double like the spec's code.
// Box and triangle are zero outside their width, so that a renderer sampling past the
// support gets no weight from them.
extern "C" {

RtFloat RiGaussianFilter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth) {
  double u = 2.0 * x / xwidth, v = 2.0 * y / ywidth;
  return RtFloat(std::exp(-2.0 * (u * u + v * v)));
}

RtFloat RiBoxFilter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth) {
  return std::fabs(x) <= 0.5f * xwidth && std::fabs(y) <= 0.5f * ywidth ? 1.0f : 0.0f;
}

RtFloat RiTriangleFilter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth) {
  double hx = 0.5 * xwidth, hy = 0.5 * ywidth;
  double fx = 1.0 - std::fabs(x) / hx, fy = 1.0 - std::fabs(y) / hy;
  return fx > 0 && fy > 0 ? RtFloat(fx * fy) : 0.0f;
}

// Radial, with a support of radius 2 whatever the widths (as in the spec).
RtFloat RiCatmullRomFilter(RtFloat x, RtFloat y, RtFloat, RtFloat) {
  double r2 = double(x) * x + double(y) * y;
  double r = std::sqrt(r2);
  if (r >= 2.0) return 0.0f;
  if (r < 1.0) return RtFloat(3.0 * r * r2 - 5.0 * r2 + 2.0);
  return RtFloat(-r * r2 + 5.0 * r2 - 8.0 * r + 4.0);
}

RtFloat RiSincFilter(RtFloat x, RtFloat y, RtFloat, RtFloat) {
  auto sinc = [](double t) { return t == 0.0 ? 1.0 : std::sin(std::numbers::pi * t) / (std::numbers::pi * t); };
  return RtFloat(sinc(x) * sinc(y));
}

}  // extern "C"

namespace ribfarm::ri {

std::optional<std::string_view> standardFilterName(RtFilterFunc f) {
  const std::pair<RtFilterFunc, std::string_view> standard[] = {
      {RiGaussianFilter, "gaussian"},      {RiBoxFilter, "box"}, {RiTriangleFilter, "triangle"},
      {RiCatmullRomFilter, "catmull-rom"}, {RiSincFilter, "sinc"},
  };
  for (const auto& [filter, name] : standard)
    if (filter == f) return name;
  return std::nullopt;
}

}  // namespace ribfarm::ri
