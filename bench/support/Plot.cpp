#include "bench/support/Plot.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace ribfarm::bench {
namespace {

using Color = std::array<float, 3>;

const char* font() {
  static const char* path = [] {
    for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/dejavu/DejaVuSans.ttf"})
      if (std::filesystem::exists(p)) return p;
    return static_cast<const char*>(nullptr);
  }();
  return path;
}

// A qualitative palette that stays apart in print (Okabe-Ito).
Color palette(size_t i) {
  static const Color colors[] = {{0.0f, 0.45f, 0.70f}, {0.84f, 0.37f, 0.0f}, {0.0f, 0.62f, 0.45f},
                                 {0.80f, 0.47f, 0.65f}, {0.34f, 0.71f, 0.91f}, {0.90f, 0.62f, 0.0f},
                                 {0.0f, 0.0f, 0.0f},     {0.60f, 0.60f, 0.60f}};
  return colors[i % std::size(colors)];
}

struct Axis {
  bool log = true;
  double lo = 0, hi = 1;
  int from = 0, to = 1;  // pixels

  double value(double v) const { return log ? std::log10(v) : v; }
  int pixel(double v) const { return from + int(std::lround((value(v) - lo) / (hi - lo) * (to - from))); }
};

Axis axis(const std::vector<PlotSeries>& series, bool log, bool isX, int from, int to) {
  Axis a{log, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), from, to};
  for (const auto& s : series)
    for (const auto& p : s.points) {
      double v = isX ? p.x : p.y;
      if (log && !(v > 0)) continue;
      a.lo = std::min(a.lo, a.value(v));
      a.hi = std::max(a.hi, a.value(v));
    }
  if (!std::isfinite(a.lo)) a.lo = 0, a.hi = 1;
  if (log) {
    a.lo = std::floor(a.lo);
    a.hi = std::max(std::ceil(a.hi), a.lo + 1);
  } else {
    double pad = (a.hi - a.lo) * 0.05 + 1e-12;
    a.lo -= pad;
    a.hi += pad;
  }
  return a;
}

void text(OIIO::ImageBuf& image, int x, int y, const std::string& s, int size, Color c) {
  if (font() && !s.empty()) OIIO::ImageBufAlgo::render_text(image, x, y, s, size, font(), {c[0], c[1], c[2]});
}

std::string tickText(const Axis& a, double t) {
  char buf[32];
  if (a.log) std::snprintf(buf, sizeof buf, "1e%d", int(t));
  else std::snprintf(buf, sizeof buf, "%.3g", t);
  return buf;
}

}  // namespace

bool writePlot(const std::string& path, const std::vector<PlotSeries>& series, const PlotOptions& o,
               std::string* error) {
  OIIO::ImageBuf image(OIIO::ImageSpec(o.width, o.height, 3, OIIO::TypeDesc::UINT8));
  OIIO::ImageBufAlgo::fill(image, {1.f, 1.f, 1.f});
  const int left = 90, right = o.width - 260, top = 60, bottom = o.height - 70;
  Axis x = axis(series, o.logX, true, left, right), y = axis(series, o.logY, false, bottom, top);
  const Color grid{0.88f, 0.88f, 0.88f}, ink{0.f, 0.f, 0.f};

  // Grid and ticks: each decade on log axes, ten steps on linear ones.
  auto ticks = [](const Axis& a) {
    std::vector<double> t;
    double step = a.log ? 1 : (a.hi - a.lo) / 10;
    for (double v = a.log ? a.lo : a.lo; v <= a.hi + 1e-9; v += step) t.push_back(v);
    return t;
  };
  for (double t : ticks(x)) {
    int px = x.from + int(std::lround((t - x.lo) / (x.hi - x.lo) * (x.to - x.from)));
    OIIO::ImageBufAlgo::render_line(image, px, top, px, bottom, {grid[0], grid[1], grid[2]});
    text(image, px - 14, bottom + 20, tickText(x, t), 14, ink);
  }
  for (double t : ticks(y)) {
    int py = y.from + int(std::lround((t - y.lo) / (y.hi - y.lo) * (y.to - y.from)));
    OIIO::ImageBufAlgo::render_line(image, left, py, right, py, {grid[0], grid[1], grid[2]});
    text(image, 20, py + 5, tickText(y, t), 14, ink);
  }
  OIIO::ImageBufAlgo::render_box(image, left, top, right, bottom, {ink[0], ink[1], ink[2]});
  text(image, left, 28, o.title, 18, ink);
  text(image, (left + right) / 2 - 60, o.height - 25, o.xLabel, 16, ink);
  text(image, 10, top - 10, o.yLabel, 14, ink);

  for (size_t k = 0; k < series.size(); ++k) {
    const Color c = palette(k);
    const std::vector<float> cv{c[0], c[1], c[2]};
    const PlotSeries& s = series[k];
    bool havePrevious = false;
    int previousX = 0, previousY = 0;
    for (const PlotPoint& p : s.points) {
      if ((o.logX && !(p.x > 0)) || (o.logY && !(p.y > 0))) continue;
      int px = x.pixel(p.x), py = y.pixel(p.y);
      if (s.connect && havePrevious) OIIO::ImageBufAlgo::render_line(image, previousX, previousY, px, py, cv);
      OIIO::ImageBufAlgo::render_box(image, px - 3, py - 3, px + 3, py + 3, cv, true);
      text(image, px + 6, py - 6, p.label, 12, c);
      havePrevious = true;
      previousX = px;
      previousY = py;
    }
    int ly = top + 10 + int(k) * 22;
    OIIO::ImageBufAlgo::render_box(image, right + 15, ly - 10, right + 27, ly + 2, cv, true);
    text(image, right + 34, ly + 2, s.name, 14, ink);
  }
  if (!image.write(path)) {
    if (error) *error = path + ": " + image.geterror();
    return false;
  }
  return true;
}

}  // namespace ribfarm::bench
