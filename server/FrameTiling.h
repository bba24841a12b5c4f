#pragma once
// How a frame is cut into tasks, without sockets or clocks: the grid of tiles (the job's
// COLUMNSxROWS, or "auto" from how many frames and workers there are), each tile's crop
// window, and the pixel window a crop covers.
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/state/Options.h"

namespace ribfarm::server {

using Grid = std::array<int, 2>;  // columns, rows

// Tiles per frame for "auto": whole frames while there are at least as many frames as
// workers; otherwise enough tiles that every worker gets four, none under 32 pixels a side.
Grid autoGrid(size_t frames, size_t workers, int width, int height);
// "COLUMNSxROWS" (1 to 64 each); nullopt for any other text.
std::optional<Grid> parseGrid(const std::string& text);
// A frame's grid: the job's when it names one, else auto for `jobFrames` and `workers`.
Grid frameGrid(const std::optional<Grid>& jobGrid, size_t jobFrames, size_t workers, const state::Options& options);

// The crop windows of a frame's tasks: its crop window cut by `grid`, tiles too small to
// hold a pixel left out; a frame keeps at least its whole window.
std::vector<std::array<float, 4>> taskCrops(const state::Options& options, Grid grid);

// The pixels a crop window covers in the frame's image.
struct PixelWindow {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  uint64_t pixels() const { return uint64_t(std::max(0, width)) * uint64_t(std::max(0, height)); }
  bool operator==(const PixelWindow&) const = default;
};
PixelWindow pixelWindow(const std::array<float, 4>& crop, const state::Options& options);

}  // namespace ribfarm::server
