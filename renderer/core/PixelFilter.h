#pragma once
// The pixel filters of PixelFilter (RISpec 3.2 appendix E), as the renderer weights samples.
// Widths are full widths in pixels; the support is [-xwidth/2, xwidth/2] x [-ywidth/2, ywidth/2].
#include <cmath>
#include <cstddef>
#include <optional>
#include <string_view>

namespace ribfarm::core {

enum class FilterKind { Box, Triangle, CatmullRom, Gaussian, Sinc, Mitchell, BlackmanHarris, Disk };

class PixelFilter {
 public:
  // nullopt for an unknown name. "separable-X" gives X evaluated as f(x) * f(y).
  static std::optional<PixelFilter> named(std::string_view name, float xwidth, float ywidth);

  float operator()(float x, float y) const {
    const float tx = x / xRadius(), ty = y / yRadius();
    // The box, the commonest filter, without a call: one inside the support.
    if (kind_ == FilterKind::Box) return std::fabs(tx) > 1 || std::fabs(ty) > 1 ? 0.f : 1.f;
    return separable_ ? profile(tx) * profile(ty) : profile(std::sqrt(tx * tx + ty * ty));
  }
  // A weight in three steps, for the filter pass: each axis's term, the two joined, then the
  // weight, with weight<separable()>(joined<separable()>(xTerm(x), yTerm(y))) ==
  // operator()(x, y) bit for bit. A sample's x term serves every pixel row of a column and its
  // y term every pixel of a row, so the pass computes each once per column or row it reaches,
  // not once a pixel. A radial filter's terms are the squared offsets over the radii, and
  // weight() calls the profile (a gaussian's expf) only inside the support: of the samples a
  // filter two pixels wide looks at (its pixel's and its 8 neighbours'), about two thirds lie
  // outside. sqrt(r2) > 1 exactly when r2 > 1 + 2^-23, whose root rounds to 1.
  float xTerm(float x) const { return term(x / xRadius()); }
  float yTerm(float y) const { return term(y / yRadius()); }
  // kSeparable is separable(), for loops compiled for one or the other.
  template <bool kSeparable>
  float joined(float xTerm, float yTerm) const {
    return kSeparable ? xTerm * yTerm : xTerm + yTerm;
  }
  template <bool kSeparable>
  float weight(float joinedTerms) const {
    if (kSeparable) return joinedTerms;
    constexpr float kJustAboveOne = 0x1.000002p0f;
    if (joinedTerms > kJustAboveOne) return 0;
    // The default filter without the profile's call and switch.
    const float r = std::sqrt(joinedTerms);
    return kind_ == FilterKind::Gaussian ? gaussian(r) : profile(r);
  }
  float xRadius() const { return xwidth_ * 0.5f; }
  float yRadius() const { return ywidth_ * 0.5f; }
  FilterKind kind() const { return kind_; }
  bool separable() const { return separable_; }

 private:
  PixelFilter(FilterKind kind, bool separable, float xwidth, float ywidth)
      : kind_(kind), separable_(separable), xwidth_(xwidth), ywidth_(ywidth) {}
  // The 1-D profile at t in [-1, 1] (t = offset / radius), zero outside.
  float profile(float t) const;
  // An axis's term at t = offset / radius: operator()'s factor if separable, else t squared.
  float term(float t) const {
    if (!separable_) return t * t;
    return kind_ == FilterKind::Box ? (std::fabs(t) > 1 ? 0.f : 1.f) : profile(t);
  }
  // RISpec's exp(-2 (2x/w)^2), shifted to reach zero at the edge, at a = |t| <= 1.
  static float gaussian(float a) { return (std::exp(-2 * a * a) - std::exp(-2.0f)) / (1 - std::exp(-2.0f)); }

  FilterKind kind_;
  bool separable_;
  float xwidth_, ywidth_;
};

}  // namespace ribfarm::core
