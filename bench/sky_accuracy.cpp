// Accuracy against cost of the thesis sky's optical depth, per method: the cielo listing, the
// exact form, the cielo_trapecio march (thesis defaults, the dome's settings, k and increment
// sweeps; jittered, so bias and spread over seeds), the bounded-step quadrature at several
// tolerances, Gauss-Legendre n = 4..64, in float and double; and the radial model on grazing
// rays. Errors are against the long-double references of renderer/atmosphere/Reference.h.
// Prints a table and writes sky-accuracy.csv into the output directory, and from it
// sky-accuracy.png (bench/plots/sky_accuracy.py, when python3 has matplotlib).
//
//   bench_sky_accuracy [DIR] [--rays N] [--seeds N] [--image-seeds N] [--no-image]   (DIR defaults to out/sky-accuracy/)
// and then the image-level table (sky_image_accuracy.cpp): sky-image-accuracy.csv and .png.
// docs/sky-accuracy.md was made with `bench_sky_accuracy docs` (Release build).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "bench/sky_image_accuracy.h"
#include "bench/support/PlotScript.h"
#include "renderer/atmosphere/BoundedStepQuadrature.h"
#include "renderer/atmosphere/GaussLegendre.h"
#include "renderer/atmosphere/OpticalDepth.h"
#include "renderer/atmosphere/RadialAtmosphere.h"
#include "renderer/atmosphere/Reference.h"
#include "renderer/atmosphere/ThesisTrapezoid.h"
#include "renderer/atmosphere/Transmittance.h"
#include "renderer/sl/Random.h"

namespace ribfarm::bench {
namespace {

using atmosphere::Real;
using atmosphere::Rgb;

constexpr double kPi = 3.14159265358979323846;
constexpr double kImageRays = 600.0 * 400.0;  // one ray per pixel of the thesis frame

// The thesis dome (Annex 5): densidad 50, decremento 200, shader space centred on the camera,
// dome radius 2000 and finintegral 20, so every method integrates te = 20 - 0.0001.
constexpr double kA = 50, kB = 200, kZ0 = 0, kTe = 19.9999;

struct Row {
  std::string method, precision, parameter;
  double nsPerRay = 0, evaluations = 0;
  double maxRel = 0, meanRel = 0, bias = 0, sd = 0;
  std::array<double, 3> maxT{};  // |T - T_ref| per channel, factors (1, 2.25, 21)
  bool jittered = false;
};

template <class T>
using Method = std::function<std::pair<T, int>(size_t ray, T jitter)>;

struct Problem {
  std::vector<Real> reference;  // per ray
  int seeds = 1;
};

template <class T>
Row measure(std::string method, std::string precision, std::string parameter, const Problem& problem,
            const std::vector<std::vector<T>>& jitter, bool jittered, const Method<T>& f) {
  Row row;
  row.method = std::move(method);
  row.precision = std::move(precision);
  row.parameter = std::move(parameter);
  row.jittered = jittered;
  size_t n = problem.reference.size();
  int seeds = jittered ? problem.seeds : 1;
  double sumAbs = 0, sumBias = 0, sumVar = 0, evals = 0;
  for (size_t i = 0; i < n; ++i) {
    Real ref = problem.reference[i];
    auto refT = atmosphere::transmittance<Real>(ref, atmosphere::kTrapecioChannelFactors);
    double mean = 0, meanSq = 0;
    for (int s = 0; s < seeds; ++s) {
      auto [tau, count] = f(i, jittered ? jitter[size_t(s)][i] : T(0.5));
      evals += count;
      double rel = ref > 0 ? double((Real(tau) - ref) / ref) : double(tau);
      row.maxRel = std::max(row.maxRel, std::fabs(rel));
      sumAbs += std::fabs(rel);
      mean += rel;
      meanSq += rel * rel;
      auto t = atmosphere::transmittance<T>(tau, atmosphere::kTrapecioChannelFactors);
      for (size_t c = 0; c < 3; ++c) row.maxT[c] = std::max(row.maxT[c], double(std::fabs(Real(t[c]) - refT[c])));
    }
    mean /= seeds;
    sumBias += mean;
    sumVar += std::max(0.0, meanSq / seeds - mean * mean);
  }
  row.meanRel = sumAbs / double(n * size_t(seeds));
  row.bias = sumBias / double(n);
  row.sd = std::sqrt(sumVar / double(n));
  row.evaluations = evals / double(n * size_t(seeds));

  // Time: whole passes over the rays for 40 ms, five times; the fastest window counts (the
  // others lost time to other processes on a shared machine).
  using Clock = std::chrono::steady_clock;
  volatile double sink = 0;
  row.nsPerRay = 1e300;
  for (int window = 0; window < 5; ++window) {
    long passes = 0;
    auto start = Clock::now();
    double elapsed = 0;
    do {
      double sum = 0;
      for (size_t i = 0; i < n; ++i) sum += double(f(i, jittered ? jitter[0][i] : T(0.5)).first);
      sink = sink + sum;
      ++passes;
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } while (elapsed < 0.04);
    row.nsPerRay = std::min(row.nsPerRay, elapsed * 1e9 / double(passes * long(n)));
  }
  return row;
}

template <class T>
void planarRows(std::vector<Row>& rows, int rayCount, int seeds, const char* precision) {
  // Elevations from the horizon to 45 degrees up: the sky in the upper half of a thesis frame
  // (rays below the horizon end on the ground, not in the dome).
  std::vector<T> zd(static_cast<size_t>(rayCount));
  for (int i = 0; i < rayCount; ++i)
    zd[size_t(i)] = T(std::sin(45.0 * (i + 0.5) / rayCount * kPi / 180));
  const atmosphere::ExponentialDensity<T> air{T(kA), T(kB)};
  const T z0 = T(kZ0), te = T(kTe);
  Problem problem{{}, seeds};
  for (T d : zd) problem.reference.push_back(atmosphere::planarReferenceTau(air.A, air.B, z0, d, te));
  std::vector<std::vector<T>> jitter(size_t(seeds), std::vector<T>(zd.size()));
  for (int s = 0; s < seeds; ++s)
    for (size_t i = 0; i < zd.size(); ++i)
      jitter[size_t(s)][i] = T(sl::ShadingRandom(core::SampleKey{0, int(i), 0, uint32_t(s)}, 0).next());

  auto add = [&](const char* method, std::string parameter, bool jittered, Method<T> f) {
    rows.push_back(measure<T>(method, precision, std::move(parameter), problem, jitter, jittered, f));
  };
  add("thesis-analytic", "listing", false, [&](size_t i, T) {
    return std::pair{atmosphere::thesisAnalyticTau(air, {z0, zd[i], te}), 1};
  });
  add("exact", "", false, [&](size_t i, T) { return std::pair{atmosphere::exactTau(air, {z0, zd[i], te}), 1}; });
  auto white = [](T) { return Rgb<T>{1, 1, 1}; };
  auto trapezoid = [&](const char* name, atmosphere::TrapezoidSettings<T> s) {
    std::string p = "k=" + std::to_string(int(s.k));
    p += " min=";
    p += std::to_string(double(s.minStep)).substr(0, 7);
    p += " max=";
    p += std::to_string(double(s.maxStep)).substr(0, 5);
    add(name, p, true, [&, s](size_t i, T u) {
      auto m = atmosphere::thesisTrapezoid(air, z0, zd[i], te, s, u, white, atmosphere::TrapezoidOutput::VolumeAndTau);
      return std::pair{m.tau, m.steps};
    });
  };
  trapezoid("trapezoid-defaults", atmosphere::TrapezoidSettings<T>{});
  trapezoid("trapezoid-dome", atmosphere::TrapezoidSettings<T>::dome());
  for (T k : {T(10), T(200), T(1000)}) {
    auto s = atmosphere::TrapezoidSettings<T>::dome();
    s.k = k;
    trapezoid("trapezoid-k", s);
  }
  for (auto [lo, hi] : {std::pair{T(1e-4), T(0.1)}, std::pair{T(1e-5), T(0.02)}}) {
    auto s = atmosphere::TrapezoidSettings<T>::dome();
    s.minStep = lo;
    s.maxStep = hi;
    trapezoid("trapezoid-increment", s);
  }
  for (double tol : {1e-2, 1e-4, 1e-6, 1e-9, 1e-12}) {
    if (sizeof(T) == sizeof(float) && tol < 1e-6) continue;  // below float rounding
    char p[32];
    std::snprintf(p, sizeof p, "tol=%g", tol);
    add("bounded-step", p, false, [&, tol](size_t i, T) {
      auto q = atmosphere::boundedStepTau(air, {z0, zd[i], te}, T(tol));
      return std::pair{q.value, q.evaluations};
    });
  }
  for (int n : {4, 8, 16, 32, 64})
    add("gauss-legendre", "n=" + std::to_string(n), false,
        [&, n](size_t i, T) { return std::pair{atmosphere::gaussLegendreTau(air, {z0, zd[i], te}, n), n}; });
}

// The radial model on grazing rays: ground R = 1, B = 400, observer 1e-3 above it, zenith
// angles 85 to 91 degrees, 2.5 long (through the periapsis below the horizon).
void radialRows(std::vector<Row>& rows, int rayCount) {
  const atmosphere::RadialDensity<double> air{50, 400, 1};
  std::vector<atmosphere::RadialRay<double>> rays;
  Problem problem;
  for (int i = 0; i < rayCount; ++i) {
    double a = (85 + 6.0 * (i + 0.5) / rayCount) * kPi / 180;
    rays.push_back({{0, 0, 1.001}, {std::sin(a), 0, std::cos(a)}, 2.5});
    const auto& r = rays.back();
    problem.reference.push_back(atmosphere::radialReferenceTau(
        {50, 400, 1}, {{r.origin[0], r.origin[1], r.origin[2]}, {r.direction[0], r.direction[1], r.direction[2]}, r.te},
        atmosphere::ReferenceRule::TanhSinh));
  }
  std::vector<std::vector<double>> noJitter(1, std::vector<double>(rays.size(), 0.5));
  rows.push_back(measure<double>("radial-chapman", "double", "", problem, noJitter, false, [&](size_t i, double) {
    return std::pair{atmosphere::radialChapmanTau(air, rays[i]), 0};
  }));
  for (int n : {8, 16, 32, 64}) {
    rows.push_back(measure<double>("radial-gauss-legendre", "double", "n=" + std::to_string(n), problem, noJitter,
                                   false, [&, n](size_t i, double) {
                                     return std::pair{atmosphere::radialGaussLegendreTau(air, rays[i], n), n};
                                   }));
  }
}

void printTable(const std::vector<Row>& rows, FILE* out) {
  std::fprintf(out, "%-22s %-6s %-26s %9s %9s %8s %10s %10s %10s %10s %9s %9s %9s\n", "method", "prec", "parameter",
               "ns/ray", "ms/image", "evals", "max|rel|", "mean|rel|", "bias", "sd", "max|dT|r", "max|dT|g",
               "max|dT|b");
  for (const auto& r : rows)
    std::fprintf(out, "%-22s %-6s %-26s %9.1f %9.2f %8.1f %10.2e %10.2e %10.2e %10.2e %9.2e %9.2e %9.2e\n",
                 r.method.c_str(), r.precision.c_str(), r.parameter.c_str(), r.nsPerRay, r.nsPerRay * kImageRays * 1e-6,
                 r.evaluations, r.maxRel, r.meanRel, r.bias, r.sd, r.maxT[0], r.maxT[1], r.maxT[2]);
}

bool writeCsv(const std::filesystem::path& path, const std::vector<Row>& rows) {
  std::ofstream out(path);
  out << "method,precision,parameter,ns_per_ray,ms_per_600x400_image,evaluations_per_ray,max_abs_rel_tau,"
         "mean_abs_rel_tau,bias_rel_tau,sd_rel_tau,max_abs_T_r,max_abs_T_g,max_abs_T_b,jittered\n";
  out.precision(6);
  for (const auto& r : rows)
    out << r.method << ',' << r.precision << ",\"" << r.parameter << "\"," << r.nsPerRay << ','
        << r.nsPerRay * kImageRays * 1e-6 << ',' << r.evaluations << ',' << r.maxRel << ',' << r.meanRel << ','
        << r.bias << ',' << r.sd << ',' << r.maxT[0] << ',' << r.maxT[1] << ',' << r.maxT[2] << ','
        << (r.jittered ? 1 : 0) << '\n';
  return bool(out);
}

}  // namespace
}  // namespace ribfarm::bench

int main(int argc, char** argv) {
  using namespace ribfarm::bench;
  CLI::App app{"Optical-depth accuracy against time for the thesis sky methods"};
  std::string dir = "out/sky-accuracy/";
  int rays = 2048, seeds = 16;
  app.add_option("dir", dir, "output directory for sky-accuracy.csv and .png, sky-image-accuracy.csv and .png");
  app.add_option("--rays", rays, "rays per method")->check(CLI::Range(16, 1 << 20));
  app.add_option("--seeds", seeds, "jitter seeds for the trapezoid march")->check(CLI::Range(1, 1024));
  SkyImageOptions image;
  bool noImage = false;
  app.add_option("--image-seeds", image.seeds, "jitter seeds for the trapezoid images")->check(CLI::Range(1, 1024));
  app.add_flag("--no-image", noImage, "only the per-ray table (no 600x400 images)");
  CLI11_PARSE(app, argc, argv);

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "bench_sky_accuracy: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
    return 1;
  }
  std::vector<Row> rows;
  planarRows<double>(rows, rays, seeds, "double");
  planarRows<float>(rows, rays, seeds, "float");
  radialRows(rows, rays);
  std::printf("Thesis dome: A = %g, B = %g, z0 = %g, te = %g; %d rays, elevation 0..45 degrees; jittered methods "
              "over %d seeds.\nRadial rows: R = 1, B = 400, observer 1e-3 up, zenith 85..91 degrees, length 2.5.\n"
              "ms/image = ns/ray x 240,000 (600x400, one ray per pixel).\n\n",
              kA, kB, kZ0, kTe, rays, seeds);
  printTable(rows, stdout);
  const Row* analytic = nullptr;
  const Row* dome = nullptr;
  for (const auto& r : rows) {
    if (r.method == "thesis-analytic" && r.precision == "float") analytic = &r;
    if (r.method == "trapezoid-dome" && r.precision == "float") dome = &r;
  }
  if (analytic && dome)
    std::printf("\ncielo_trapecio (dome settings) / cielo listing, time per ray in float: %.1fx\n",
                dome->nsPerRay / analytic->nsPerRay);

  std::filesystem::path out(dir);
  if (!writeCsv(out / "sky-accuracy.csv", rows)) {
    std::fprintf(stderr, "bench_sky_accuracy: cannot write %s\n", (out / "sky-accuracy.csv").c_str());
    return 1;
  }
  std::printf("wrote %s\n", (out / "sky-accuracy.csv").c_str());
  drawPlot("sky_accuracy", out / "sky-accuracy.csv", out / "sky-accuracy.png");
  if (!noImage && !runSkyImageAccuracy(out, image)) return 1;
  return 0;
}
