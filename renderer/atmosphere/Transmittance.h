#pragma once
// Per-channel transmittance and volume compositing as the thesis sky shaders use them.
// tau is spread over RGB with factors 1, 2.25 and 21 (blue scatters most); the two listings
// order them differently, and both orders are kept here by name.
//
// Usage (cielo):           Volume<float> v = cieloVolume(tau, li);  compositeOver(Ci, Oi, v, 1);
// Usage (cielo_trapecio):  compositeOver(Ci, Oi, march.volume, kTrapecioEmissionScale);
#include <array>
#include <cmath>

namespace ribfarm::atmosphere {

template <class T>
using Rgb = std::array<T, 3>;

// `cielo` writes Ov = (exp(-21 tau), exp(-2.25 tau), exp(-tau)): red gets the largest factor.
inline constexpr Rgb<double> kCieloChannelFactors = {21, 2.25, 1};
// `cielo_trapecio` writes 1 - (exp(-tau), exp(-2.25 tau), exp(-21 tau)): blue the largest, the
// physically sensible order (Rayleigh scattering grows toward blue).
inline constexpr Rgb<double> kTrapecioChannelFactors = {1, 2.25, 21};
// `cielo_trapecio` composites Ci = 15 * Cv + (1 - Ov) * Ci (as printed).
inline constexpr double kTrapecioEmissionScale = 15;

// T_c = exp(-tau * factor_c), in [0,1] for tau >= 0 (tau from any method here is finite).
template <class T>
Rgb<T> transmittance(T tau, const Rgb<double>& factors) {
  return {std::exp(-tau * T(factors[0])), std::exp(-tau * T(factors[1])), std::exp(-tau * T(factors[2]))};
}

// A volume's premultiplied colour and opacity (Cv, Ov of the listings).
template <class T>
struct Volume {
  Rgb<T> color{};
  Rgb<T> opacity{};
};

// `cielo`: Ov = transmittance with the cielo factors, Cv = li * Ov. Quirk: what the listing
// calls opacity is the transmittance, so clear air (tau = 0) is opaque with the light's colour
// and dense air lets the background through; with the cielo factors blue is the least
// attenuated and therefore the strongest, which is what makes the thesis sky blue.
template <class T>
Volume<T> cieloVolume(T tau, const Rgb<T>& li) {
  Volume<T> v;
  v.opacity = transmittance(tau, kCieloChannelFactors);
  for (size_t c = 0; c < 3; ++c) v.color[c] = li[c] * v.opacity[c];
  return v;
}

// Ci = emissionScale * Cv + (1 - Ov) * Ci, Oi = Ov + (1 - Ov) * Oi: the volume in front of what
// the ray saw.
template <class T>
void compositeOver(Rgb<T>& Ci, Rgb<T>& Oi, const Volume<T>& v, T emissionScale) {
  for (size_t c = 0; c < 3; ++c) {
    Ci[c] = emissionScale * v.color[c] + (1 - v.opacity[c]) * Ci[c];
    Oi[c] = v.opacity[c] + (1 - v.opacity[c]) * Oi[c];
  }
}

}  // namespace ribfarm::atmosphere
