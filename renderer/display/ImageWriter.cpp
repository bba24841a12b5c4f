#include "renderer/display/ImageWriter.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "renderer/core/SampleHash.h"
#include "renderer/imageio/ImageModule.h"
#include "renderer/imageio/WriteImage.h"
#include "renderer/state/ScreenSpaces.h"

namespace ribfarm::display {
namespace {

namespace fs = std::filesystem;

void report(const rib::DiagnosticSink& sink, rib::Severity severity, rib::ErrorCode code, std::string message) {
  rib::report(sink, {}, "Display", code, severity, std::move(message));
}

// PRMan's depth drivers: "zfile" writes the camera depth with the camera's matrices, "shadow"
// the same as a tiled, MIP-mapped shadow map (what MakeShadow makes of a zfile).
bool isDepthMap(const std::string& type) { return type == "shadow" || type == "zfile"; }

std::string extensionFor(const std::string& type) {
  if (type == "png") return ".png";
  if (type == "shadow") return ".shad";
  if (type == "zfile") return ".zfile";
  if (type == "openexr" || type == "exr") return ".exr";
  if (type == "jpeg" || type == "jpg") return ".jpg";
  return ".tif";  // "file", "tiff", "framebuffer" and anything else a TIFF can hold
}

struct Channels {
  bool color = false, alpha = false, depth = false;
};

std::optional<Channels> channelsFor(const std::string& mode) {
  if (mode == "rgb") return Channels{true, false, false};
  if (mode == "rgba") return Channels{true, true, false};
  if (mode == "z") return Channels{false, false, true};
  if (mode == "rgbz") return Channels{true, false, true};
  if (mode == "rgbaz") return Channels{true, true, true};
  if (mode == "a") return Channels{false, true, false};
  return std::nullopt;
}

std::vector<state::Display> displaysOf(const state::FrameScene& frame) {
  std::vector<state::Display> displays = frame.options.displays;
  if (displays.empty()) displays.push_back({"ribrender.tif", "file", "rgba", {}});
  return displays;
}

// The file a display writes: its name without a leading '+', the type's extension when it
// has none, under `outputDir` when relative.
fs::path displayPath(const state::Display& d, const std::string& outputDir) {
  std::string name = d.name.empty() ? "ribrender" : d.name;
  if (name[0] == '+') name.erase(0, 1);
  fs::path path(name);
  if (!path.has_extension()) path += extensionFor(d.type);
  if (!outputDir.empty() && path.is_relative()) path = fs::path(outputDir) / path;
  return path;
}

// The format a display is written in: the one its file name says, but a depth map's name
// (x.shad, x.zfile) says nothing an image library knows: TIFF unless it ends in .exr.
std::string formatFor(const state::Display& d, const fs::path& path) {
  if (!isDepthMap(d.type)) return path.string();
  return path.extension() == ".exr" ? "openexr" : "tiff";
}

// The camera's matrices as the texture system reads them from a depth or shadow map.
void addCameraMatrices(const state::FrameScene& frame, std::vector<imageio::Attribute>& attributes) {
  const state::Matrix4 toCamera = frame.worldToCamera.first();
  const state::Matrix4 toScreen = toCamera * state::screenSpaces(frame.options).cameraToUnitScreen();
  auto put = [&](const char* name, const state::Matrix4& m) {
    imageio::Matrix44 f;
    for (size_t i = 0; i < 16; ++i) f[i] = float(m.elements()[i]);
    attributes.push_back({name, f});
  };
  put("worldtocamera", toCamera);
  put("worldtoscreen", toScreen);
}

}  // namespace

std::vector<std::string> displayFiles(const state::FrameScene& frame, const std::string& outputDir) {
  std::vector<std::string> files;
  for (const state::Display& d : displaysOf(frame)) files.push_back(displayPath(d, outputDir).lexically_normal().string());
  return files;
}

bool prepareDisplays(const state::FrameScene& frame, const std::string& outputDir, const rib::DiagnosticSink& sink) {
  bool ok = true;
  for (const state::Display& d : displaysOf(frame)) {
    const fs::path path = displayPath(d, outputDir);
    const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!ec && access(dir.c_str(), W_OK) != 0) ec.assign(errno, std::generic_category());
    if (!ec && fs::is_directory(path)) ec = std::make_error_code(std::errc::is_a_directory);
    if (!ec) continue;
    report(sink, rib::Severity::Error, rib::ErrorCode::System,
           "cannot write display \"" + d.name + "\" to " + path.string() + ": " + ec.message() + "; frame " +
               std::to_string(frame.frameNumber) + " not rendered");
    ok = false;
  }
  return ok;
}

std::vector<std::string> writeDisplays(const state::FrameScene& frame, const image::RenderedImage& image,
                                       const ImageWriteInfo& info, const rib::DiagnosticSink& sink) {
  const state::Options& o = frame.options;

  const state::Quantizer rgba = o.quantizers.count("rgba") ? o.quantizers.at("rgba") : state::Quantizer{255, 0, 255, 0.5f};

  std::vector<std::string> written;
  for (const state::Display& d : displaysOf(frame)) {
    auto channels = channelsFor(d.mode);
    if (isDepthMap(d.type) && d.mode != "z") {
      report(sink, rib::Severity::Warning, rib::ErrorCode::BadToken,
             "display \"" + d.name + "\": a " + d.type + " display holds depth alone; mode \"" + d.mode + "\" read as \"z\"");
      channels = Channels{false, false, true};
    } else if (!channels) {
      report(sink, rib::Severity::Warning, rib::ErrorCode::BadToken, "display \"" + d.name + "\": unknown mode \"" + d.mode + "\"; rgba written");
      channels = Channels{true, true, false};
    }
    const fs::path path = displayPath(d, info.outputDir);
    if (d.type == "framebuffer")
      report(sink, rib::Severity::Info, rib::ErrorCode::NoError, "framebuffer display \"" + d.name + "\" written to " + path.string());

    const int nc = (channels->color ? 3 : 0) + (channels->alpha ? 1 : 0) + (channels->depth ? 1 : 0);
    // Quantized 8 or 16 bit when the rgba quantizer asks for it and no depth is stored.
    bool quantize = rgba.one != 0 && !channels->depth;
    const imageio::PixelType format = !quantize ? imageio::PixelType::Float
                                      : rgba.max <= 255 ? imageio::PixelType::UInt8
                                                        : imageio::PixelType::UInt16;
    imageio::ImageLayout layout;
    layout.width = image.width;
    layout.height = image.height;
    layout.channels = nc;
    layout.x = image.x0;
    layout.y = image.y0;
    layout.fullWidth = image.fullWidth;
    layout.fullHeight = image.fullHeight;
    if (channels->color) layout.channelNames = {"R", "G", "B"};
    if (channels->alpha) {
      layout.channelNames.push_back("A");
      layout.alphaChannel = int(layout.channelNames.size()) - 1;
    }
    if (channels->depth) {
      layout.channelNames.push_back("Z");
      layout.zChannel = int(layout.channelNames.size()) - 1;
    }
    std::vector<imageio::Attribute> attributes = {
        {"Software", std::string("ribfarm ribrender")},
        {"ribfarm:frame", frame.frameNumber},
        {"ribfarm:render_seconds", float(info.renderSeconds)},
    };
    if (channels->depth) addCameraMatrices(frame, attributes);

    std::vector<float> pixels(size_t(image.width) * size_t(image.height) * size_t(nc));
    const auto quantizeRows = [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < image.width; ++x) {
          size_t at = size_t(y) * size_t(image.width) + size_t(x);
          const float* p = &image.rgba[at * 4];
          float c[4] = {p[0], p[1], p[2], p[3]};
          for (int k = 0; k < 3; ++k) {
            float v = o.gain * c[k];
            c[k] = o.gamma != 1 && v > 0 ? std::pow(v, 1 / o.gamma) : v;
          }
          float* out = &pixels[at * size_t(nc)];
          int n = 0;
          // Dither from the pixel's own hash, so any split of the frame quantizes alike.
          const uint64_t seed = quantize ? core::SampleKey{frame.frameNumber, image.x0 + x, image.y0 + y, 0xffffu}.seed() : 0;
          auto put = [&](float v, int channel) {
            if (quantize) {
              float dither = rgba.ditherAmplitude * (2 * core::sample1D(seed, uint32_t(channel)) - 1);
              v = std::clamp(std::round(float(rgba.one) * v + dither), float(rgba.min), float(rgba.max));
            }
            out[n++] = v;
          };
          if (channels->color)
            for (int k = 0; k < 3; ++k) put(c[k], k);
          if (channels->alpha) put(c[3], 3);
          if (channels->depth) out[n++] = image.depth[at];
        }
    };
    if (info.forEachRows)
      info.forEachRows(image.height, quantizeRows);
    else
      quantizeRows(0, image.height);
    if (d.type == "shadow") {
      // The depth as a tiled, MIP-mapped shadow map, as MakeShadow makes of a zfile.
      const std::string why = imageio::imageLibrary().makeTexture(imageio::TextureMode::Shadow, {layout, attributes, pixels.data()},
                                                  path.string(), {formatFor(d, path), {}, {}, {}});
      if (why.empty())
        written.push_back(path.string());
      else
        report(sink, rib::Severity::Error, rib::ErrorCode::System, "cannot write display \"" + d.name + "\" to " + path.string() + ": " + why);
      continue;
    }
    // Quantized values are whole numbers in the file's integer range: hand them over as such.
    imageio::WriteResult result;
    if (format == imageio::PixelType::UInt8) {
      std::vector<uint8_t> q(pixels.begin(), pixels.end());
      result = imageio::writeImage(path.string(), formatFor(d, path), layout, attributes, format, q.data());
    } else if (format == imageio::PixelType::UInt16) {
      std::vector<uint16_t> q(pixels.begin(), pixels.end());
      result = imageio::writeImage(path.string(), formatFor(d, path), layout, attributes, format, q.data());
    } else {
      result = imageio::writeImage(path.string(), formatFor(d, path), layout, attributes, format, pixels.data());
    }
    if (!result.opened) {
      report(sink, rib::Severity::Error, rib::ErrorCode::System, "cannot write display \"" + d.name + "\" to " + path.string() + ": " + result.error);
      continue;
    }
    if (!result.error.empty()) {
      report(sink, rib::Severity::Error, rib::ErrorCode::DiskFull, "writing " + path.string() + " failed: " + result.error);
      continue;
    }
    written.push_back(path.string());
  }
  return written;
}

}  // namespace ribfarm::display
