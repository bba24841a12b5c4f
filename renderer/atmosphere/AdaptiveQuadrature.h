#pragma once
// Globally adaptive Gauss-Kronrod (7/15 points, as QUADPACK's QAG): the interval with the
// largest error estimate is halved until the estimated total error is within tolerance.
// Used where no derivative bound gives a step (the radial atmosphere).
//
// Usage: auto q = adaptiveGaussKronrod<double>(f, breakpoints, relTol, absTol);
// breakpoints (at least two, increasing) seed the partition: put them where the integrand
// changes scale, since any adaptive rule can miss a feature none of its nodes sees.
// The estimate |K15 - G7| bounds the error of G7; the returned K15 value is far more accurate
// for smooth integrands, so the estimate is conservative there.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

namespace ribfarm::atmosphere {

template <class T>
struct AdaptiveResult {
  T value = 0;
  T error = 0;  // estimated absolute error
  int evaluations = 0;
  bool converged = false;
};

namespace detail {

// Kronrod nodes (descending, the last is 0) and weights; Gauss weights of the odd nodes.
inline constexpr std::array<long double, 8> kKronrodNodes = {
    0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
    0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
    0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
    0.207784955007898467600689403773245L, 0.0L};
inline constexpr std::array<long double, 8> kKronrodWeights = {
    0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
    0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
    0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
    0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
inline constexpr std::array<long double, 4> kGaussWeights = {
    0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
    0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};

template <class T>
struct Interval {
  T a, b, value, error;
  bool operator<(const Interval& o) const { return error < o.error; }
};

template <class T, class F>
Interval<T> kronrod15(F& f, T a, T b) {
  T half = (b - a) / 2, mid = a + half;
  T fc = f(mid);
  T kronrod = T(kKronrodWeights[7]) * fc, gauss = T(kGaussWeights[3]) * fc;
  for (size_t i = 0; i < 7; ++i) {
    T dx = half * T(kKronrodNodes[i]);
    T pair = f(mid - dx) + f(mid + dx);
    kronrod += T(kKronrodWeights[i]) * pair;
    if (i % 2 == 1) gauss += T(kGaussWeights[i / 2]) * pair;
  }
  return {a, b, kronrod * half, std::fabs((kronrod - gauss) * half)};
}

}  // namespace detail

template <class T, class F>
AdaptiveResult<T> adaptiveGaussKronrod(F&& f, std::span<const T> breakpoints, T relTol, T absTol,
                                       int maxIntervals = 2000) {
  AdaptiveResult<T> q;
  std::vector<detail::Interval<T>> heap;
  for (size_t i = 0; i + 1 < breakpoints.size(); ++i)
    if (breakpoints[i + 1] > breakpoints[i]) heap.push_back(detail::kronrod15<T>(f, breakpoints[i], breakpoints[i + 1]));
  q.evaluations = int(heap.size()) * 15;
  std::make_heap(heap.begin(), heap.end());
  auto total = [&](T detail::Interval<T>::*field) {
    T sum = 0;
    for (const auto& i : heap) sum += i.*field;
    return sum;
  };
  while (!heap.empty()) {
    q.value = total(&detail::Interval<T>::value);
    q.error = total(&detail::Interval<T>::error);
    if (q.error <= std::max(absTol, relTol * std::fabs(q.value))) {
      q.converged = true;
      break;
    }
    if (int(heap.size()) >= maxIntervals) break;
    std::pop_heap(heap.begin(), heap.end());
    detail::Interval<T> worst = heap.back();
    T mid = worst.a + (worst.b - worst.a) / 2;
    if (!(mid > worst.a && mid < worst.b)) break;  // no finer interval exists in T
    heap.back() = detail::kronrod15<T>(f, worst.a, mid);
    std::push_heap(heap.begin(), heap.end());
    heap.push_back(detail::kronrod15<T>(f, mid, worst.b));
    std::push_heap(heap.begin(), heap.end());
    q.evaluations += 30;
  }
  return q;
}

}  // namespace ribfarm::atmosphere
