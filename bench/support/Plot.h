#pragma once
// Scatter plots for benchmark reports, drawn with OpenImageIO into a PNG: log-log or linear
// axes with decade ticks, one colour per series with a legend, and a label per point.
// Text needs a TrueType font (fonts-dejavu-core, installed by deploy/install-deps.sh);
// without one the plot is drawn without text.
#include <string>
#include <vector>

namespace ribfarm::bench {

struct PlotPoint {
  double x = 0, y = 0;
  std::string label;  // drawn beside the point; may be empty
};

struct PlotSeries {
  std::string name;
  std::vector<PlotPoint> points;
  bool connect = true;  // a line through the points in order
};

struct PlotOptions {
  std::string title, xLabel, yLabel;
  bool logX = true, logY = true;
  int width = 900, height = 600;
};

// One series for each family that has rows (families have a `name` and `connect`): its points
// are toPoint(r) for the rows r with belongs(family, r), in the rows' order.
template <class Families, class Rows, class Belongs, class ToPoint>
std::vector<PlotSeries> seriesByFamily(const Families& families, const Rows& rows, Belongs belongs, ToPoint toPoint) {
  std::vector<PlotSeries> series;
  for (const auto& f : families) {
    PlotSeries s{f.name, {}, f.connect};
    for (const auto& r : rows)
      if (belongs(f, r)) s.points.push_back(toPoint(r));
    if (!s.points.empty()) series.push_back(std::move(s));
  }
  return series;
}

// Writes the plot; false with `error` set when the file cannot be written.
bool writePlot(const std::string& path, const std::vector<PlotSeries>& series, const PlotOptions& options,
               std::string* error = nullptr);

}  // namespace ribfarm::bench
