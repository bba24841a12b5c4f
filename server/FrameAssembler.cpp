#include "server/FrameAssembler.h"

#include <unistd.h>

#include <filesystem>

#include "farm/TileCodec.h"
#include "renderer/display/ImageWriter.h"

namespace ribfarm::server {
namespace fs = std::filesystem;

AssembledFrame writeFrame(const state::FrameScene& outputs, const std::vector<image::RenderedImage>& tiles,
                          const std::string& outDir, double renderSeconds, int number) {
  AssembledFrame result;
  const std::string frameName = "frame " + std::to_string(number);
  if (tiles.empty()) {
    result.error = frameName + ": no tiles to assemble";
    return result;
  }
  // The frame's window is the union of its tiles' windows.
  image::RenderedImage image;
  image.fullWidth = tiles[0].fullWidth;
  image.fullHeight = tiles[0].fullHeight;
  int x0 = image.fullWidth, y0 = image.fullHeight, x1 = 0, y1 = 0;
  for (const image::RenderedImage& t : tiles) {
    x0 = std::min(x0, t.x0);
    y0 = std::min(y0, t.y0);
    x1 = std::max(x1, t.x0 + t.width);
    y1 = std::max(y1, t.y0 + t.height);
  }
  image.x0 = x0;
  image.y0 = y0;
  image.width = std::max(0, x1 - x0);
  image.height = std::max(0, y1 - y0);
  image.rgba.assign(size_t(image.width) * size_t(image.height) * 4, 0.0f);
  image.depth.assign(size_t(image.width) * size_t(image.height), 0.0f);
  for (const image::RenderedImage& t : tiles)
    if (!farm::placeTile(t, image)) {
      result.error = frameName + ": a tile does not fit the frame";
      return result;
    }

  std::error_code ec;
  fs::create_directories(outDir.empty() ? "." : outDir, ec);
  const fs::path out = outDir.empty() ? fs::path(".") : fs::path(outDir);
  const fs::path scratch = out / (".ribfarm-frame-" + std::to_string(outputs.frameNumber) + "-" + std::to_string(getpid()));
  fs::remove_all(scratch, ec);
  fs::create_directories(scratch, ec);
  std::string diagnostics;
  auto sink = [&](const rib::Diagnostic& d) {
    if (d.severity >= rib::Severity::Error) diagnostics += d.format() + "\n";
  };
  // Displays in subdirectories ("sub/frame.tif") get theirs in the scratch directory first.
  std::vector<std::string> written;
  if (display::prepareDisplays(outputs, scratch.string(), sink))
    written = display::writeDisplays(outputs, image, {scratch.string(), renderSeconds, {}}, sink);
  if (!diagnostics.empty()) {
    diagnostics.pop_back();
    // The scratch directory is the coordinator's own: messages name the output directory.
    const std::string hidden = scratch.string();
    for (size_t at; (at = diagnostics.find(hidden)) != std::string::npos;) diagnostics.replace(at, hidden.size(), out.string());
    result.error = frameName + ": " + diagnostics;
    fs::remove_all(scratch, ec);
    return result;
  }
  for (const std::string& file : written) {
    fs::path relative = fs::path(file).lexically_relative(scratch);
    fs::path target = out / relative;
    fs::create_directories(target.parent_path(), ec);
    fs::rename(file, target, ec);
    if (ec) {
      result.error = frameName + ": cannot move " + file + " to " + target.string() + ": " + ec.message();
      break;
    }
    result.files.push_back(target.lexically_normal().string());
  }
  fs::remove_all(scratch, ec);
  return result;
}

}  // namespace ribfarm::server
