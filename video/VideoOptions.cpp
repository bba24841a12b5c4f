#include "video/VideoOptions.h"

#include <algorithm>
#include <filesystem>

#include "video/VideoError.h"

namespace ribfarm::video {
namespace {

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::optional<Container> parseContainer(std::string_view name) {
  std::string n = lowercase(std::string(name));
  if (n == "mp4") return Container::Mp4;
  if (n == "avi") return Container::Avi;
  if (n == "mkv" || n == "matroska") return Container::Matroska;
  return std::nullopt;
}

std::optional<Codec> parseCodec(std::string_view name) {
  std::string n = lowercase(std::string(name));
  if (n == "h264" || n == "x264") return Codec::H264;
  if (n == "mjpeg") return Codec::Mjpeg;
  if (n == "ffv1" || n == "lossless") return Codec::Ffv1;
  return std::nullopt;
}

std::string_view containerName(Container c) {
  switch (c) {
    case Container::FromExtension: return "from extension";
    case Container::Mp4: return "mp4";
    case Container::Avi: return "avi";
    case Container::Matroska: return "mkv";
  }
  return "?";
}

std::string_view codecName(Codec c) {
  switch (c) {
    case Codec::FromContainer: return "from container";
    case Codec::H264: return "h264";
    case Codec::Mjpeg: return "mjpeg";
    case Codec::Ffv1: return "ffv1";
  }
  return "?";
}

ResolvedFormat resolveFormat(const std::string& path, const VideoOptions& options) {
  Container container = options.container;
  if (container == Container::FromExtension) {
    std::string ext = std::filesystem::path(path).extension().string();
    auto fromExt = parseContainer(ext.empty() ? ext : ext.substr(1));
    if (!fromExt) {
      std::string message = path;
      message.append(": cannot tell the container from the extension \"").append(ext);
      message.append("\" (use .mp4, .avi or .mkv, or choose the container)");
      throw VideoError(message);
    }
    container = *fromExt;
  }
  Codec codec = options.codec;
  if (codec == Codec::FromContainer) {
    codec = container == Container::Mp4 ? Codec::H264 : container == Container::Avi ? Codec::Mjpeg : Codec::Ffv1;
  }
  // MP4 has no registered FFV1 mapping that players read; AVI and Matroska take all three.
  if (container == Container::Mp4 && codec == Codec::Ffv1) {
    std::string message = path;
    message.append(": FFV1 cannot go in MP4; use .mkv or .avi for the lossless video");
    throw VideoError(message);
  }
  if (options.fps <= 0 || options.fps > 1000) {
    std::string message = path;
    message.append(": frame rate ").append(std::to_string(options.fps)).append(" is outside (0, 1000]");
    throw VideoError(message);
  }
  return {container, codec};
}

}  // namespace ribfarm::video
