#pragma once
// What kind of video to write: container, codec and their quality settings. The defaults give
// an MP4 any player opens; the container follows the file's extension unless chosen.
#include <optional>
#include <string>
#include <string_view>

namespace ribfarm::video {

enum class Container { FromExtension, Mp4, Avi, Matroska };

// H264: libx264, yuv420p (limited range), CRF and preset; the file a user shares.
// Mjpeg: every frame a full-range JPEG (yuvj420p); what editors and the thesis's AVI took.
// Ffv1: lossless FFV1 on 8-bit RGB (bgr0, coded with FFV1's reversible colour transform), so
//   decoded frames equal the source bit for bit; RGB rather than yuv444p because 8-bit
//   RGB -> YUV -> RGB does not round-trip exactly.
enum class Codec { FromContainer, H264, Mjpeg, Ffv1 };

struct VideoOptions {
  Container container = Container::FromExtension;
  Codec codec = Codec::FromContainer;
  double fps = 24;
  // H.264 constant rate factor, 0 (lossless) .. 51. 16 keeps rendered frames (sharp coloured
  // edges, where 4:2:0 chroma loses most) at 40 dB PSNR or more in RGB.
  int crf = 16;
  std::string preset = "medium";  // x264 preset: ultrafast .. veryslow
  int mjpegQscale = 2;            // MJPEG quantiser scale: 2 (best) .. 31
};

// Names as the command line spells them: "mp4", "avi", "mkv"; "h264", "mjpeg", "ffv1".
std::optional<Container> parseContainer(std::string_view name);
std::optional<Codec> parseCodec(std::string_view name);
std::string_view containerName(Container c);
std::string_view codecName(Codec c);

// The container and codec a file gets: explicit choices first, then the extension (.mp4,
// .avi, .mkv), then the container's usual codec (MP4: H.264, AVI: MJPEG, Matroska: FFV1).
// Throws VideoError naming the path when nothing fits or the pair cannot be muxed.
struct ResolvedFormat {
  Container container;
  Codec codec;
};
ResolvedFormat resolveFormat(const std::string& path, const VideoOptions& options);

}  // namespace ribfarm::video
