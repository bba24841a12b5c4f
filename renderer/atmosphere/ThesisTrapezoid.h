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

#include "renderer/atmosphere/ExponentialDensity.h"
#include "renderer/atmosphere/Transmittance.h"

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
  T tau = 0;         // sum of the segment optical depths: the trapezoid's estimate of tau (TrapezoidOutput::VolumeAndTau)
  int steps = 0;     // samples taken: the listing's nincrementos up to where the march ended
};

// What the caller needs: a shader only Cv and Ov, so its march ends once the air is opaque in
// every channel; the accuracy benchmark also the trapezoid's tau, which goes on growing.
enum class TrapezoidOutput { Volume, VolumeAndTau };

// The listing's march, with the work that cannot change a bit of its result left out:
//  - the light is collected only where it enters, li g (1 - Ov): not where the density has
//    underflowed to 0 (in float once B z > 104: the empty air above, where most of the
//    listing's samples and their shadow rays fall) nor once Ov is 1 in every channel;
//  - the march ends at a zero density on a ray going up (zd >= 0: every later density is 0
//    too, so every later segment adds 0 to Cv, Ov and tau), and, for TrapezoidOutput::Volume,
//    once Ov is 1 in every channel ((1 - Ov) is then 0 in both updates);
//  - the segment's transmittances are not evaluated once Ov is 1 in every channel.
// tests/atmosphere/ThesisTrapezoidTest.cpp compares it with a sample-by-sample transcription
// of the listing.
template <class T, class LightAt>
TrapezoidMarch<T> thesisTrapezoid(const ExponentialDensity<T>& d, T z0, T zd, T te, const TrapezoidSettings<T>& s,
                                  T jitter, LightAt&& lightAt, TrapezoidOutput output = TrapezoidOutput::Volume) {
  TrapezoidMarch<T> m;
  Rgb<T>& Cv = m.volume.color;
  Rgb<T>& Ov = m.volume.opacity;
  auto density = [&](T t) { return saturate(d.A * std::exp(-d.B * (z0 + t * zd))); };
  auto step = [&](T g) { return std::min(std::max(1 / (s.k * g + T(0.001)), s.minStep), s.maxStep); };
  auto opaque = [&] { return Ov[0] == 1 && Ov[1] == 1 && Ov[2] == 1; };
  T t = s.start;
  if (!(t < te)) return m;
  T g = density(t);
  Rgb<T> li = g > 0 ? lightAt(t) : Rgb<T>{};
  T ss = jitter * std::min(step(g), te - t);
  t += ss;
  m.steps = 1;
  if (g == 0 && zd >= 0) return m;
  while (t <= te) {
    T gLast = g;
    Rgb<T> liLast = li;
    g = density(t);
    T tau = T(0.5) * ss * (g + gLast);
    m.tau += tau;
    ++m.steps;
    if (!opaque()) {
      li = g > 0 ? lightAt(t) : Rgb<T>{};
      Rgb<T> kept = transmittance(tau, kTrapecioChannelFactors);
      for (size_t c = 0; c < 3; ++c) {
        T dO = 1 - kept[c];
        T dC = T(0.5) * ss * (li[c] * g + liLast[c] * gLast) * dO;
        Cv[c] += (1 - Ov[c]) * dC;
        Ov[c] += (1 - Ov[c]) * dO;
      }
    } else if (output == TrapezoidOutput::Volume) {
      break;
    }
    if (g == 0 && zd >= 0) break;
    ss = std::max(std::min(step(g), te - t), T(kTrapecioLeastStep));
    T next = t + ss;
    if (!(next > t)) break;
    t = next;
  }
  m.tau = saturate(m.tau);
  return m;
}

}  // namespace ribfarm::atmosphere
