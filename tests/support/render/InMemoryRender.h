#pragma once
// Renders RIB text in memory: the graphics state turns it into frames, renderFrame draws them.
#include <memory>
#include <string>
#include <vector>

#include "renderer/render/FrameRenderer.h"
#include "renderer/rib/RibReader.h"
#include "renderer/state/GraphicsState.h"

namespace ribfarm::render::testing {

// Turns shading reuse (ShadingCells.h, on by default) off: for the tests that measure what each
// camera sample integrates, or compare with shaders or hiders that shade every sample.
inline const std::string kEverySampleShaded = "Option \"render\" \"float shadingreuse\" [0]\n";

inline std::vector<std::shared_ptr<const state::FrameScene>> scenes(const std::string& rib, std::vector<std::string>* messages = nullptr) {
  std::vector<std::shared_ptr<const state::FrameScene>> frames;
  auto sink = [&](const rib::Diagnostic& d) {
    if (messages) messages->push_back(d.format());
  };
  state::GraphicsState gs([&](std::shared_ptr<const state::FrameScene> f) { frames.push_back(std::move(f)); }, sink);
  rib::RibReader reader(gs, sink);
  reader.feed(rib.data(), rib.size());
  reader.finish();
  gs.finish();
  return frames;
}

inline image::RenderedImage renderOne(const std::string& rib, RenderSettings settings = {}, std::vector<std::string>* messages = nullptr) {
  auto frames = scenes(rib, messages);
  if (frames.empty()) return {};
  auto sink = [&](const rib::Diagnostic& d) {
    if (messages) messages->push_back(d.format());
  };
  auto image = renderFrame(*frames.front(), settings, sink);
  return image ? *image : image::RenderedImage{};
}

// Channel c of pixel (x, y) of the full image.
inline float pixel(const image::RenderedImage& im, int x, int y, int c) {
  return im.rgba[(size_t(y - im.y0) * size_t(im.width) + size_t(x - im.x0)) * 4 + size_t(c)];
}

}  // namespace ribfarm::render::testing
