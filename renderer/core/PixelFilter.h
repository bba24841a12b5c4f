#pragma once
// The pixel filters of PixelFilter (RISpec 3.2 appendix E), as the renderer weights samples.
// Widths are full widths in pixels; the support is [-xwidth/2, xwidth/2] x [-ywidth/2, ywidth/2].
#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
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
  // Calls use(i, w) for each sample i of `at` (anything with x and y) whose weight w about the
  // pixel centre (cx, cy) is not zero, in order, w as operator() gives it. A radial filter finds
  // the samples inside its support first, in a loop the compiler vectorises, and calls the
  // profile (a gaussian's expf) only for those: of the samples a filter two pixels wide looks
  // at (its pixel's and its 8 neighbours'), about two thirds lie outside. sqrt(r2) > 1 exactly
  // when r2 > 1 + 2^-23, whose root rounds to 1.
  template <class Position, class Use>
  void weigh(std::span<const Position> at, float cx, float cy, Use&& use) const {
    if (kind_ == FilterKind::Box || separable_) {
      for (size_t i = 0; i < at.size(); ++i)
        if (const float w = (*this)(at[i].x - cx, at[i].y - cy); w != 0) use(i, w);
      return;
    }
    const float rx = xRadius(), ry = yRadius();
    constexpr size_t kChunk = 64;
    float r2[kChunk];
    for (size_t first = 0; first < at.size(); first += kChunk) {
      const size_t n = std::min(kChunk, at.size() - first);
      for (size_t i = 0; i < n; ++i) {
        const float tx = (at[first + i].x - cx) / rx, ty = (at[first + i].y - cy) / ry;
        r2[i] = tx * tx + ty * ty;
      }
      constexpr float kJustAboveOne = 0x1.000002p0f;
      for (size_t i = 0; i < n; ++i) {
        if (r2[i] > kJustAboveOne) continue;
        // The default filter without the profile's call and switch.
        const float w = kind_ == FilterKind::Gaussian ? gaussian(std::sqrt(r2[i])) : profile(std::sqrt(r2[i]));
        if (w != 0) use(first + i, w);
      }
    }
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
  // RISpec's exp(-2 (2x/w)^2), shifted to reach zero at the edge, at a = |t| <= 1.
  static float gaussian(float a) { return (std::exp(-2 * a * a) - std::exp(-2.0f)) / (1 - std::exp(-2.0f)); }

  FilterKind kind_;
  bool separable_;
  float xwidth_, ywidth_;
};

}  // namespace ribfarm::core
