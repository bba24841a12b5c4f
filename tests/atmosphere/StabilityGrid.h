#pragma once
// The stability grid of issue 4: every combination of these, for every method.
#include <array>

namespace ribfarm::atmosphere::grid {

inline constexpr std::array<double, 9> kZd = {0, 1e-12, -1e-12, 1e-7, -1e-7, 1e-4, -1e-4, 1, -1};
inline constexpr std::array<double, 5> kZ0 = {-2, -0.23, -0.1, 0, 1e3};
inline constexpr std::array<double, 5> kB = {0, 1e-9, 4, 400, 4e4};
inline constexpr std::array<double, 2> kA = {0, 60};
inline constexpr std::array<double, 4> kTe = {0, 3, 20, 1e6};  // the 0 and 1e6, and the shaders' 3 and 20

// Calls f(A, B, z0, zd, te) for every grid point.
template <class F>
void forEachGridPoint(F&& f) {
  for (double A : kA)
    for (double B : kB)
      for (double z0 : kZ0)
        for (double zd : kZd)
          for (double te : kTe) f(A, B, z0, zd, te);
}

}  // namespace ribfarm::atmosphere::grid
