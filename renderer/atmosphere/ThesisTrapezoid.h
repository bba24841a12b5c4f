#pragma once
// Shader `cielo_trapecio` of the thesis (Annex 3): the adaptive trapezoid march with colour
// and opacity accumulated per segment, as printed.
//
// Usage from the shader (li is what `illuminance` collects at a sample, or `colorilum`):
//   TrapezoidSettings<float> s;                          // the shader's parameter defaults
//   float te = trapezoidEnd(length(I), s);               // min(|I|, finintegral) - 0.0001
//   auto march = thesisTrapezoid(air, z0, zd, te, s, rng.next(),
//                                [&](float t) { return lightAt(origin + t * IN); });
//   compositeOver(Ci, Oi, march.volume, float(kTrapecioEmissionScale));
//
// The march: density g = A exp(-B z) at each sample; step ss = clamp(1 / (k g + 0.001),
// incrementomin, incrementomax), never past te; the first step is that times a random number
// (jitter) and later steps are at least 0.0005; per segment tau = ss/2 (g + g_last),
// dO = 1 - exp(-tau (1, 2.25, 21)), dC = ss/2 (li g + li_last g_last) * dO, front to back
// Cv += (1 - Ov) dC, Ov += (1 - Ov) dO. Quirks kept: the emission is density times opacity
// (it grows without bound with the density, hence the 15 in the composite); a last step that
// rounds past te is dropped. Densities saturate (saturatedTau) so no Inf or NaN can form, and
// a step that no longer advances t (float at large t) ends the march instead of hanging.
#include <algorithm>
#include <cmath>

#include "ExponentialDensity.h"
#include "Transmittance.h"

namespace ribfarm::atmosphere {

template <class T>
struct TrapezoidSettings {
  T start = 0;        // iniciointegral
  T end = 100;        // finintegral
  T minStep = T(0.01);  // incrementomin
  T maxStep = T(2.5);   // incrementomax
  T k = 50;

  // What the thesis sky dome passed (BovedaCeleste, Annex 5).
  static TrapezoidSettings dome() { return {0, 20, T(0.001), T(0.5), 70}; }
};

inline constexpr double kTrapecioEndMargin = 0.0001;
inline constexpr double kTrapecioLeastStep = 0.0005;

template <class T>
T trapezoidEnd(T rayLength, const TrapezoidSettings<T>& s) {
  return std::min(rayLength, s.end) - T(kTrapecioEndMargin);
}

template <class T>
struct TrapezoidMarch {
  Volume<T> volume;  // Cv, Ov
  T tau = 0;         // sum of the segment optical depths: the trapezoid's estimate of tau
  int steps = 0;     // the listing's nincrementos
};

template <class T, class LightAt>
TrapezoidMarch<T> thesisTrapezoid(const ExponentialDensity<T>& d, T z0, T zd, T te, const TrapezoidSettings<T>& s,
                                  T jitter, LightAt&& lightAt) {
  TrapezoidMarch<T> m;
  auto density = [&](T t) { return saturate(d.A * std::exp(-d.B * (z0 + t * zd))); };
  auto step = [&](T g) { return std::min(std::max(1 / (s.k * g + T(0.001)), s.minStep), s.maxStep); };
  T t = s.start;
  if (!(t < te)) return m;
  T g = density(t);
  Rgb<T> li = lightAt(t);
  T ss = jitter * std::min(step(g), te - t);
  t += ss;
  m.steps = 1;
  while (t <= te) {
    T gLast = g;
    Rgb<T> liLast = li;
    g = density(t);
    li = lightAt(t);
    T tau = T(0.5) * ss * (g + gLast);
    m.tau += tau;
    Rgb<T> kept = transmittance(tau, kTrapecioChannelFactors);
    for (size_t c = 0; c < 3; ++c) {
      T dO = 1 - kept[c];
      T dC = T(0.5) * ss * (li[c] * g + liLast[c] * gLast) * dO;
      m.volume.color[c] += (1 - m.volume.opacity[c]) * dC;
      m.volume.opacity[c] += (1 - m.volume.opacity[c]) * dO;
    }
    ss = std::max(std::min(step(g), te - t), T(kTrapecioLeastStep));
    T next = t + ss;
    ++m.steps;
    if (!(next > t)) break;
    t = next;
  }
  m.tau = saturate(m.tau);
  return m;
}

}  // namespace ribfarm::atmosphere
