#include "renderer/atmosphere/GaussLegendre.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace ribfarm::atmosphere {
namespace {

struct LongRule {
  std::vector<long double> nodes, weights;
};

// Roots of P_n by Newton from Tricomi's estimate; weights 2 / ((1 - x^2) P_n'(x)^2).
LongRule computeRule(int n) {
  LongRule rule;
  rule.nodes.resize(size_t(n));
  rule.weights.resize(size_t(n));
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    long double x = std::cos(pi * (i + 0.75L) / (n + 0.5L)), derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      long double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1);
      long double dx = p1 / derivative;
      x -= dx;
      if (std::fabs(dx) < 1e-21L) break;
    }
    long double w = 2 / ((1 - x * x) * derivative * derivative);
    rule.nodes[size_t(i)] = -x;
    rule.nodes[size_t(n - 1 - i)] = x;
    rule.weights[size_t(i)] = rule.weights[size_t(n - 1 - i)] = w;
  }
  if (n % 2) rule.nodes[size_t(n / 2)] = 0;
  return rule;
}

template <class T>
struct Rules {
  std::array<std::vector<T>, kMaxGaussLegendrePoints + 1> nodes, weights;
  Rules() {
    for (int n = 1; n <= kMaxGaussLegendrePoints; ++n) {
      LongRule r = computeRule(n);
      nodes[size_t(n)].assign(r.nodes.begin(), r.nodes.end());
      weights[size_t(n)].assign(r.weights.begin(), r.weights.end());
    }
  }
};

}  // namespace

template <class T>
QuadratureRule<T> gaussLegendreRule(int n) {
  if (n < 1 || n > kMaxGaussLegendrePoints) {
    std::string text = "Gauss-Legendre: ";
    text += std::to_string(n);
    text += " points; 1 to 64 are available";
    throw std::invalid_argument(text);
  }
  static const Rules<T> rules;  // built once, thread-safe
  return {rules.nodes[size_t(n)], rules.weights[size_t(n)]};
}

template QuadratureRule<float> gaussLegendreRule<float>(int);
template QuadratureRule<double> gaussLegendreRule<double>(int);
template QuadratureRule<long double> gaussLegendreRule<long double>(int);

}  // namespace ribfarm::atmosphere
