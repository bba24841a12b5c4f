#pragma once
// Writes a rendered frame to its Display outputs through OpenImageIO: Exposure (gain and
// gamma), Imager "background", Quantize with dither, modes rgb/rgba/z/rgbz, and metadata;
// depth with the camera's worldtocamera and worldtoscreen matrices, and the "zfile" and
// "shadow" (tiled shadow map) drivers.
#include <functional>
#include <string>

#include "renderer/image/RenderedImage.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/state/FrameScene.h"

namespace ribfarm::display {

// Runs quantize(y0, y1) over the rows [0, height) in any split: each pixel is a function of its
// own values. Empty: all rows at once, on the caller's thread (the coordinator loads no TBB).
using ForEachRows = std::function<void(int height, const std::function<void(int y0, int y1)>& quantize)>;

struct ImageWriteInfo {
  std::string outputDir;  // prefix for relative display names ("" = as given)
  double renderSeconds = 0;
  ForEachRows forEachRows;
};

// Makes every display's directory and checks it takes a file, before a frame is rendered
// for nothing. False when one cannot be written, reported naming the display.
bool prepareDisplays(const state::FrameScene& frame, const std::string& outputDir, const rib::DiagnosticSink& sink);

// The files writeDisplays writes for `frame` under `outputDir` (relative names inside it), in
// the order it writes them.
std::vector<std::string> displayFiles(const state::FrameScene& frame, const std::string& outputDir);

// Writes every display of the frame (a frame without Display gets "ribrender.tif").
// Returns the files written; failures are reported naming the display.
std::vector<std::string> writeDisplays(const state::FrameScene& frame, const image::RenderedImage& image,
                                       const ImageWriteInfo& info, const rib::DiagnosticSink& sink);

}  // namespace ribfarm::display
