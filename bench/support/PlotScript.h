#pragma once
// A benchmark's plot, drawn from the CSV it wrote by the plot's matplotlib script in
// bench/plots/ (`python3 bench/plots/NAME.py CSV PNG [OPTIONS]`), so that a plot is redrawn
// from a committed CSV without measuring again.
#include <string>
#include <vector>

namespace ribfarm::bench {

// Runs bench/plots/`name`.py on `csv`, writing `png`. When it cannot, says why (no python3,
// no matplotlib, the script failed) and prints the command that draws the plot: the CSV is
// the benchmark's result, and a plot that cannot be drawn fails no benchmark.
void drawPlot(const std::string& name, const std::string& csv, const std::string& png,
              const std::vector<std::string>& options = {});

}  // namespace ribfarm::bench
