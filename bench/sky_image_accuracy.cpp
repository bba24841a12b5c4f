// The thesis sky test frame per optical-depth method against a reference image.
//
// Frame: 600x400, the thesis camera (fov 55, looking level along +y) under the dome of Annex 5
// (densidad 50, decremento 200, shader space centred on the camera and tilted 5 degrees about
// x, finintegral 20: te = 19.9999). Every pixel above the world horizon is a sky ray (in the
// rendered frame the city covers some of them; the sky's arithmetic is the same). Each method
// gives tau per pixel; one composite turns tau into colour for all of them, cielo's
// (Ov = exp(-tau (21, 2.25, 1)), Ci = li Ov + (1 - Ov) Ci with the noon sun li = (1, 0.98, 0.94)
// over the dome's 0.2 grey), so the images differ only by their optical depth. The reference
// image is the same composite of the long-double closed form (planarReferenceTau).
// Metrics (ColorDifference.h): RMSE of linear RGB, CIEDE2000 of the tone-mapped image (exposure
// 1; mean, 99th percentile, max) over the sky pixels. The jittered trapezoid: each seed its own
// image; the metrics are the mean over seeds, bias the mean signed linear error of the mean
// image and sd the RMS over pixels of the per-pixel spread over seeds. Time: computing one
// image's tau (for the trapezoid: its march as the shader runs it), the fastest of three
// passes, one thread.
#include "bench/sky_image_accuracy.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <vector>

#include "bench/support/PlotScript.h"
#include "renderer/atmosphere/BoundedStepQuadrature.h"
#include "renderer/atmosphere/ColorDifference.h"
#include "renderer/atmosphere/GaussLegendre.h"
#include "renderer/atmosphere/OpticalDepth.h"
#include "renderer/atmosphere/Reference.h"
#include "renderer/atmosphere/ThesisTrapezoid.h"
#include "renderer/atmosphere/Transmittance.h"
#include "renderer/sl/Random.h"

namespace ribfarm::bench {
namespace {

using atmosphere::Real;

constexpr double kPi = 3.14159265358979323846;
constexpr double kA = 50, kB = 200, kTe = 19.9999;
constexpr double kFovDegrees = 55, kTiltDegrees = 5;
constexpr std::array<double, 3> kSun = {1, 0.98, 0.94};
constexpr double kDome = 0.2;

// Shader-space zd of every sky pixel (row-major, pixels below the world horizon left out).
std::vector<double> skyRays(const SkyImageOptions& o) {
  std::vector<double> zd;
  double half = std::tan(kFovDegrees / 2 * kPi / 180);  // RenderMan's fov spans the shorter side
  double aspect = double(o.width) / double(o.height);
  double c = std::cos(kTiltDegrees * kPi / 180), s = std::sin(kTiltDegrees * kPi / 180);
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      double X = (2 * (x + 0.5) / o.width - 1) * aspect * half, Z = (1 - 2 * (y + 0.5) / o.height) * half;
      double n = std::sqrt(X * X + 1 + Z * Z);
      double wy = 1 / n, wz = Z / n;  // world: x right, y forward, z up
      if (wz <= 0) continue;
      // Into shader space, whose y looks back along the view: the tilt lifts the horizon by 5
      // degrees ("the larger the rotation the more uniform the blue").
      zd.push_back(wy * s + wz * c);
    }
  return zd;
}

void composite(double tau, float* rgb) {
  auto Ov = atmosphere::transmittance<double>(tau, atmosphere::kCieloChannelFactors);
  for (size_t c = 0; c < 3; ++c) rgb[c] = float(kSun[c] * Ov[c] + (1 - Ov[c]) * kDome);
}

struct ImageRow {
  std::string method, precision, parameter;
  double msPerImage = 0;
  atmosphere::ImageDifference d;
  double bias = 0, sd = 0;
  bool jittered = false;
};

// tau of sky ray i; seed only for the jittered methods.
using TauOf = std::function<double(size_t i, int seed)>;

// `cost` is what is timed: what a shader pays for the pixel (tauOf itself unless given).
ImageRow measure(std::string method, std::string precision, std::string parameter, const std::vector<double>& zd,
                 const std::vector<float>& reference, int seeds, const TauOf& tauOf, const TauOf& cost) {
  ImageRow row;
  row.method = std::move(method);
  row.precision = std::move(precision);
  row.parameter = std::move(parameter);
  row.jittered = seeds > 1;
  size_t n = zd.size();
  std::vector<float> image(n * 3);
  std::vector<double> mean(n * 3, 0), meanSq(n * 3, 0);
  for (int s = 0; s < seeds; ++s) {
    for (size_t i = 0; i < n; ++i) composite(tauOf(i, s), &image[i * 3]);
    atmosphere::ImageDifference d = atmosphere::compareImages(reference.data(), image.data(), n, 1);
    row.d.rmseLinear += d.rmseLinear / seeds;
    row.d.meanDeltaE += d.meanDeltaE / seeds;
    row.d.p99DeltaE += d.p99DeltaE / seeds;
    row.d.maxDeltaE += d.maxDeltaE / seeds;
    for (size_t k = 0; k < n * 3; ++k) {
      double e = double(image[k]) - double(reference[k]);
      mean[k] += e / seeds;
      meanSq[k] += e * e / seeds;
    }
  }
  double var = 0;
  for (size_t k = 0; k < n * 3; ++k) {
    row.bias += mean[k] / double(n * 3);
    var += std::max(0.0, meanSq[k] - mean[k] * mean[k]) / double(n * 3);
  }
  row.sd = row.jittered ? std::sqrt(var) : 0;
  using Clock = std::chrono::steady_clock;
  volatile double sink = 0;
  row.msPerImage = 1e300;
  for (int pass = 0; pass < 3; ++pass) {
    auto start = Clock::now();
    double sum = 0;
    for (size_t i = 0; i < n; ++i) sum += (cost ? cost : tauOf)(i, 0);
    sink = sink + sum;
    row.msPerImage = std::min(row.msPerImage, std::chrono::duration<double>(Clock::now() - start).count() * 1e3);
  }
  return row;
}

template <class T>
void methodRows(std::vector<ImageRow>& rows, const std::vector<double>& zdAll, const std::vector<float>& reference, int seeds,
                const char* precision) {
  std::vector<T> zd(zdAll.begin(), zdAll.end());
  const atmosphere::ExponentialDensity<T> air{T(kA), T(kB)};
  const T te = T(kTe);
  auto add = [&](const char* method, std::string parameter, int n, const std::function<T(size_t, int)>& f,
                 const std::function<T(size_t, int)>& cost = {}) {
    TauOf timed;
    if (cost) timed = [&](size_t i, int s) { return double(cost(i, s)); };
    rows.push_back(measure(method, precision, std::move(parameter), zdAll, reference, n, [&](size_t i, int s) { return double(f(i, s)); },
                           timed));
    std::printf("  %s %s %s\n", method, precision, rows.back().parameter.c_str());
    std::fflush(stdout);
  };
  add("thesis-analytic", "listing", 1, [&](size_t i, int) { return atmosphere::thesisAnalyticTau(air, {T(0), zd[i], te}); });
  add("exact", "", 1, [&](size_t i, int) { return atmosphere::exactTau(air, {T(0), zd[i], te}); });
  for (double tol : {1e-2, 1e-4, 1e-6}) {
    char p[32];
    std::snprintf(p, sizeof p, "tol=%g", tol);
    add("bounded-step", p, 1, [&, tol](size_t i, int) { return atmosphere::boundedStepTau(air, {T(0), zd[i], te}, T(tol)).value; });
  }
  for (int n : {4, 16, 64})
    add("gauss-legendre", "n=" + std::to_string(n), 1,
        [&, n](size_t i, int) { return atmosphere::gaussLegendreTau(air, {T(0), zd[i], te}, n); });
  if (sizeof(T) != sizeof(float)) return;  // the thesis march runs in float, as the shader does
  auto white = [](T) { return atmosphere::Rgb<T>{1, 1, 1}; };
  auto trapezoid = [&](std::string parameter, atmosphere::TrapezoidSettings<T> s) {
    auto jitter = [](size_t i, int seed) { return T(sl::ShadingRandom(core::SampleKey{0, int(i), 0, uint32_t(seed)}, 0).next()); };
    // The image takes the march's tau; the time is the shader's march (Cv, Ov, stopping once opaque).
    add("trapezoid", std::move(parameter), seeds, [&, s](size_t i, int seed) {
      return atmosphere::thesisTrapezoid(air, T(0), zd[i], te, s, jitter(i, seed), white, atmosphere::TrapezoidOutput::VolumeAndTau).tau;
    }, [&, s](size_t i, int seed) {
      return atmosphere::thesisTrapezoid(air, T(0), zd[i], te, s, jitter(i, seed), white).volume.opacity[0];
    });
  };
  trapezoid("defaults k=50 0.01..2.5", atmosphere::TrapezoidSettings<T>{});
  trapezoid("dome k=70 0.001..0.5", atmosphere::TrapezoidSettings<T>::dome());
  for (T k : {T(10), T(200), T(1000)}) {
    auto s = atmosphere::TrapezoidSettings<T>::dome();
    s.k = k;
    trapezoid("k=" + std::to_string(int(k)) + " 0.001..0.5", s);
  }
  auto fine = atmosphere::TrapezoidSettings<T>::dome();
  fine.minStep = T(1e-4);
  fine.maxStep = T(0.1);
  trapezoid("k=70 0.0001..0.1", fine);
}

bool writeCsv(const std::filesystem::path& path, const std::vector<ImageRow>& rows, size_t pixels) {
  std::ofstream out(path);
  out << "method,precision,parameter,ms_per_image,sky_pixels,rmse_linear,mean_dE00,p99_dE00,max_dE00,bias_linear,sd_linear,seeds\n";
  out.precision(6);
  for (const auto& r : rows)
    out << r.method << ',' << r.precision << ",\"" << r.parameter << "\"," << r.msPerImage << ',' << pixels << ','
        << r.d.rmseLinear << ',' << r.d.meanDeltaE << ',' << r.d.p99DeltaE << ',' << r.d.maxDeltaE << ',' << r.bias << ','
        << r.sd << ',' << (r.jittered ? "jittered" : "1") << '\n';
  return bool(out);
}

}  // namespace

bool runSkyImageAccuracy(const std::filesystem::path& dir, const SkyImageOptions& options) {
  std::vector<double> zd = skyRays(options);
  std::vector<float> reference(zd.size() * 3);
  for (size_t i = 0; i < zd.size(); ++i)
    composite(double(atmosphere::planarReferenceTau(kA, kB, 0, Real(zd[i]), kTe)), &reference[i * 3]);
  std::printf("\nImage: %dx%d thesis sky frame, %zu sky pixels; trapezoid over %d seeds. Measuring:\n", options.width,
              options.height, zd.size(), options.seeds);
  std::vector<ImageRow> rows;
  methodRows<double>(rows, zd, reference, options.seeds, "double");
  methodRows<float>(rows, zd, reference, options.seeds, "float");
  std::printf("\n%-16s %-6s %-24s %10s %10s %9s %9s %9s %10s %9s\n", "method", "prec", "parameter", "ms/image", "RMSE lin",
              "mean dE", "p99 dE", "max dE", "bias", "sd");
  for (const auto& r : rows)
    std::printf("%-16s %-6s %-24s %10.2f %10.2e %9.2e %9.2e %9.2e %10.2e %9.2e\n", r.method.c_str(), r.precision.c_str(),
                r.parameter.c_str(), r.msPerImage, r.d.rmseLinear, r.d.meanDeltaE, r.d.p99DeltaE, r.d.maxDeltaE, r.bias, r.sd);
  if (!writeCsv(dir / "sky-image-accuracy.csv", rows, zd.size())) {
    std::fprintf(stderr, "bench_sky_accuracy: cannot write %s\n", (dir / "sky-image-accuracy.csv").c_str());
    return false;
  }
  std::printf("wrote %s\n", (dir / "sky-image-accuracy.csv").c_str());
  drawPlot("sky_image_accuracy", dir / "sky-image-accuracy.csv", dir / "sky-image-accuracy.png");
  return true;
}

}  // namespace ribfarm::bench
