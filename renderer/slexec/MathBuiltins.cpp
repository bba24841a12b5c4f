// RISpec 3.2 section 15.1: the mathematical functions, the noise family and splines, for
// floats and (component by component) for triples. Every result is finite for finite input:
// logarithms and roots of negatives, and divisions by zero, give 0.
#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

#include "renderer/sl/Builtins.h"
#include "renderer/sl/Noise.h"
#include "renderer/sl/NoiseLanes.h"
#include "renderer/sl/Spline.h"
#include "renderer/slexec/BuiltinAdapter.h"
#include "renderer/slexec/BuiltinOperations.h"

namespace ribfarm::slexec {
namespace {

float safeSqrt(float a) { return a > 0 ? std::sqrt(a) : 0.f; }
float safeLog(float a) { return a > 0 ? std::log(a) : 0.f; }
float safePow(float a, float b) {
  float r = std::pow(a, b);
  return std::isfinite(r) ? r : 0.f;
}
float safeExp(float a) { return std::exp(std::min(a, 88.f)); }
float roundHalfAway(float a) { return std::round(a); }
float signOf(float a) { return a > 0 ? 1.f : a < 0 ? -1.f : 0.f; }

template <float (*F)(float)>
Vec3f each(Vec3f v) {
  return {F(v.x), F(v.y), F(v.z)};
}
template <float (*F)(float, float)>
Vec3f each2(Vec3f a, Vec3f b) {
  return {F(a.x, b.x), F(a.y, b.y), F(a.z, b.z)};
}

float fabsf_(float a) { return std::fabs(a); }
float floorf_(float a) { return std::floor(a); }
float ceilf_(float a) { return std::ceil(a); }

// min and max over all arguments (two or more), per component.
template <bool Max>
void runMinMax(Exec& x, const Instruction& in, Mask m) {
  const int n = x.slot(in.dst).floats;
  const Operand r = x.operand(in.dst), first = x.operand(in.args[0]);
  if (in.args.size() == 2) {  // the usual min(a, b): both operands read once, before the loop
    const Operand b = x.operand(in.args[1]);
    if (r.stride == n && first.stride == n && b.stride == n &&
        packedFloats(m, n, r.base, [p = first.base, q = b.base](int i) { return Max ? std::max(p[i], q[i]) : std::min(p[i], q[i]); }))
      return;
    withWidth(n, [&](auto width) {
      const int w = width ? int(width) : n;
      forResult(x, in, m, [&](int lane) {
        const float *p = first.at(lane), *q = b.at(lane);
        float* d = r.at(lane);
        for (int i = 0; i < w; ++i) d[i] = Max ? std::max(p[i], q[i]) : std::min(p[i], q[i]);
      });
    });
    return;
  }
  forResult(x, in, m, [&](int lane) {
    float* d = r.at(lane);
    const float* p = first.at(lane);
    std::copy(p, p + n, d);
    for (size_t k = 1; k < in.args.size(); ++k) {
      const float* a = x.at(in.args[k], lane);
      for (int i = 0; i < n; ++i) d[i] = Max ? std::max(d[i], a[i]) : std::min(d[i], a[i]);
    }
  });
}

// spline([basis,] value, knots...) and spline([basis,] value, array).
template <class T>
void runSpline(Exec& x, const Instruction& in, Mask m) {
  const bool named = x.slot(in.args[0]).basic == BasicType::String;
  const sl::SplineBasis basis = named ? sl::splineBasisNamed(x.str(in.args[0])).value_or(sl::SplineBasis::CatmullRom)
                                      : sl::SplineBasis::CatmullRom;
  const size_t first = named ? 2 : 1;
  const int valueSlot = in.args[named ? 1 : 0];
  const detail::Argument result = detail::argumentOf(x, in.dst);
  forResult(x, in, m, [&](int lane) {
    std::vector<T> knots;
    for (size_t k = first; k < in.args.size(); ++k) {
      const Slot& s = x.slot(in.args[k]);
      const int count = std::max(1, s.arrayLength);
      const float* p = x.at(in.args[k], lane);
      for (int e = 0; e < count; ++e) {
        if constexpr (std::is_same_v<T, float>) knots.push_back(p[e]);
        else knots.push_back({p[3 * e], p[3 * e + 1], p[3 * e + 2]});
      }
    }
    if (sl::splineKnotError(basis, knots.size())) {  // too few knots: the first, or zero
      detail::store(x, result, lane, knots.empty() ? T{} : knots.front());
      return;
    }
    detail::store(x, result, lane, sl::spline(basis, x.f(valueSlot, lane), knots));
  });
}

// filterstep(edge, s): the filter width is how much s changes across a pixel, a derivative
// the runtime does not take yet, so this form is the unfiltered step (docs/shaders/README.md).
float filterstepUnfiltered(float edge, float s) { return sl::step(edge, s); }

}  // namespace

std::vector<BuiltinEntry> mathBuiltins() {
  using sl::mix;
  return {
      {"float radians(float)", lanewise<+[](float a) { return a * std::numbers::pi_v<float> / 180; }>},
      {"float degrees(float)", lanewise<+[](float a) { return a * 180 / std::numbers::pi_v<float>; }>},
      {"float sin(float)", lanewise<+[](float a) { return std::sin(a); }>},
      {"float asin(float)", lanewise<+[](float a) { return std::asin(std::clamp(a, -1.f, 1.f)); }>},
      {"float cos(float)", lanewise<+[](float a) { return std::cos(a); }>},
      {"float acos(float)", lanewise<+[](float a) { return std::acos(std::clamp(a, -1.f, 1.f)); }>},
      {"float tan(float)", lanewise<+[](float a) { return std::tan(a); }>},
      {"float atan(float)", lanewise<+[](float a) { return std::atan(a); }>},
      {"float atan(float, float)", lanewise<+[](float y, float x) { return std::atan2(y, x); }>},
      {"float pow(float, float)", lanewise<safePow>},
      {"float exp(float)", lanewise<safeExp>},
      {"float sqrt(float)", lanewise<safeSqrt>},
      {"float inversesqrt(float)", lanewise<+[](float a) { return a > 0 ? 1 / std::sqrt(a) : 0.f; }>},
      {"float log(float)", lanewise<safeLog>},
      {"float log(float, float)", lanewise<+[](float a, float b) {
         float d = safeLog(b);
         return d != 0 ? safeLog(a) / d : 0.f;
       }>},
      {"float mod(float, float)", lanewise<+[](float a, float b) { return sl::mod(a, b); }>},
      {"float abs(float)", lanewise<fabsf_>},
      {"float sign(float)", lanewise<signOf>},
      {"float floor(float)", lanewise<floorf_>},
      {"float ceil(float)", lanewise<ceilf_>},
      {"float round(float)", lanewise<roundHalfAway>},
      {"float step(float, float)", lanewise<+[](float e, float a) { return sl::step(e, a); }>},
      {"float smoothstep(float, float, float)", lanewise<+[](float a, float b, float v) { return sl::smoothstep(a, b, v); }>},
      {"float filterstep(float, float, \"name\", value ...)", lanewise<filterstepUnfiltered>},
      {"float filterstep(float, float, float, \"name\", value ...)",
       lanewise<+[](float e, float s1, float s2) { return sl::filterstepOver(e, s1, s2); }>},
      {"float random()", lanewise<+[](Lane l) { return l.ctx().random(); }>},
      {"color random()", lanewise<+[](Lane l) {
         float a = l.ctx().random(), b = l.ctx().random();
         return Vec3f{a, b, l.ctx().random()};
       }>},
      // Noise: float results, and triples (any of color, point, vector, normal) from noise3.
      {"float noise(float)", lanewise<+[](float a) { return sl::noise(a); }>},
      {"float noise(float, float)", lanewise<+[](float a, float b) { return sl::noise(a, b); }>},
      {"float noise(point)", overLanes<Vec3f, float, sl::noiseLanes>},
      {"float noise(point, float)", lanewise<+[](Vec3f p, float t) { return sl::noise(p, t); }>},
      {"float pnoise(float, float)", lanewise<+[](float a, float p) { return sl::pnoise(a, p); }>},
      {"float pnoise(float, float, float, float)",
       lanewise<+[](float a, float b, float pa, float pb) { return sl::pnoise(a, b, pa, pb); }>},
      {"float pnoise(point, point)", lanewise<+[](Vec3f p, Vec3f period) { return sl::pnoise(p, period); }>},
      {"float pnoise(point, float, point, float)",
       lanewise<+[](Vec3f p, float t, Vec3f pp, float tp) { return sl::pnoise(p, t, pp, tp); }>},
      {"float cellnoise(float)", lanewise<+[](float a) { return sl::cellnoise(a); }>},
      {"float cellnoise(float, float)", lanewise<+[](float a, float b) { return sl::cellnoise(a, b); }>},
      {"float cellnoise(point)", lanewise<+[](Vec3f p) { return sl::cellnoise(p); }>},
      {"float cellnoise(point, float)", lanewise<+[](Vec3f p, float t) { return sl::cellnoise(p, t); }>},
      // The triple forms are in tripleMathBuiltins().
      {"float min(float, float, ...)", runMinMax<false>},
      {"float max(float, float, ...)", runMinMax<true>},
      {"float clamp(float, float, float)", lanewise<+[](float v, float a, float b) { return sl::clamp(v, a, b); }>},
      {"float mix(float, float, float)", lanewise<+[](float a, float b, float t) { return mix(a, b, t); }>},
      {"float spline(float, float, float, float, float, ...)", runSpline<float>},
      {"float spline(string, float, float, float, float, float, ...)", runSpline<float>},
      {"float spline(float, float[])", runSpline<float>},
      {"float spline(string, float, float[])", runSpline<float>},
  };
}

// The triple forms, the same for color, point, vector and normal (the table's "T").
std::vector<BuiltinEntry> tripleMathBuiltins(const std::string& t) {
  auto s = [&](std::string text) {
    size_t at;
    while ((at = text.find('T')) != std::string::npos) text.replace(at, 1, t);
    return text;
  };
  static std::deque<std::string> keep;  // the spellings outlive the entries
  auto e = [&](std::string text, Operation run) {
    keep.push_back(s(std::move(text)));
    return BuiltinEntry{keep.back(), run};
  };
  return {
      e("T pow(T, float)", lanewise<+[](Vec3f a, float b) { return Vec3f{safePow(a.x, b), safePow(a.y, b), safePow(a.z, b)}; }>),
      e("T pow(T, T)", lanewise<each2<safePow>>),
      e("T exp(T)", lanewise<each<safeExp>>),
      e("T sqrt(T)", lanewise<each<safeSqrt>>),
      e("T mod(T, float)", lanewise<+[](Vec3f a, float b) { return Vec3f{sl::mod(a.x, b), sl::mod(a.y, b), sl::mod(a.z, b)}; }>),
      e("T mod(T, T)", lanewise<each2<+[](float a, float b) { return sl::mod(a, b); }>>),
      e("T abs(T)", lanewise<each<fabsf_>>),
      e("T sign(T)", lanewise<each<signOf>>),
      e("T floor(T)", lanewise<each<floorf_>>),
      e("T ceil(T)", lanewise<each<ceilf_>>),
      e("T round(T)", lanewise<each<roundHalfAway>>),
      e("T min(T, T, ...)", runMinMax<false>),
      e("T max(T, T, ...)", runMinMax<true>),
      e("T clamp(T, T, T)", lanewise<+[](Vec3f v, Vec3f a, Vec3f b) { return sl::clamp(v, a, b); }>),
      e("T clamp(T, float, float)", lanewise<+[](Vec3f v, float a, float b) { return sl::clamp(v, {a, a, a}, {b, b, b}); }>),
      e("T mix(T, T, float)", lanewise<+[](Vec3f a, Vec3f b, float t) { return sl::mix(a, b, t); }>),
      e("T mix(T, T, T)", lanewise<+[](Vec3f a, Vec3f b, Vec3f t) { return sl::mix(a, b, t); }>),
      e("T smoothstep(T, T, T)", lanewise<+[](Vec3f a, Vec3f b, Vec3f v) {
          return Vec3f{sl::smoothstep(a.x, b.x, v.x), sl::smoothstep(a.y, b.y, v.y), sl::smoothstep(a.z, b.z, v.z)};
        }>),
      e("T spline(float, T, T, T, T, ...)", runSpline<Vec3f>),
      e("T spline(string, float, T, T, T, T, ...)", runSpline<Vec3f>),
      e("T spline(float, T[])", runSpline<Vec3f>),
      e("T spline(string, float, T[])", runSpline<Vec3f>),
      e("T random()", lanewise<+[](Lane l) {
          float a = l.ctx().random(), b = l.ctx().random();
          return Vec3f{a, b, l.ctx().random()};
        }>),
      e("T noise(float)", lanewise<+[](float a) { return sl::noise3(a); }>),
      e("T noise(float, float)", lanewise<+[](float a, float b) { return sl::noise3(a, b); }>),
      e("T noise(point)", overLanes<Vec3f, Vec3f, sl::noise3Lanes>),
      e("T noise(point, float)", lanewise<+[](Vec3f p, float t) { return sl::noise3(p, t); }>),
      e("T pnoise(float, float)", lanewise<+[](float a, float p) { return sl::pnoise3(a, p); }>),
      e("T pnoise(float, float, float, float)",
        lanewise<+[](float a, float b, float pa, float pb) { return sl::pnoise3(a, b, pa, pb); }>),
      e("T pnoise(point, point)", lanewise<+[](Vec3f p, Vec3f period) { return sl::pnoise3(p, period); }>),
      e("T pnoise(point, float, point, float)",
        lanewise<+[](Vec3f p, float t, Vec3f pp, float tp) { return sl::pnoise3(p, t, pp, tp); }>),
      e("T cellnoise(float)", lanewise<+[](float a) { return sl::cellnoise3(a); }>),
      e("T cellnoise(float, float)", lanewise<+[](float a, float b) { return sl::cellnoise3(a, b); }>),
      e("T cellnoise(point)", lanewise<+[](Vec3f p) { return sl::cellnoise3(p); }>),
      e("T cellnoise(point, float)", lanewise<+[](Vec3f p, float t) { return sl::cellnoise3(p, t); }>),
  };
}

}  // namespace ribfarm::slexec
