#pragma once
// Reading positional arguments into the state machine's types.
#include <algorithm>
#include <array>

#include "renderer/rib/Request.h"
#include "renderer/state/FrameScene.h"

namespace ribfarm::state {

// A handle slot ('h') holds an integer or a string.
inline Handle handleArg(const rib::Arg& a) {
  if (const auto* s = std::get_if<std::string>(&a)) return *s;
  if (const auto* i = std::get_if<int32_t>(&a)) return *i;
  return int32_t(0);
}

// A fixed-size float slot (the reader has checked its length) as an array.
template <size_t N>
std::array<float, N> fixedFloats(const rib::FloatArray& v) {
  std::array<float, N> a{};
  std::copy_n(v.begin(), std::min(N, v.size()), a.begin());
  return a;
}

}  // namespace ribfarm::state
