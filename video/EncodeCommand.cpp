#include "video/EncodeCommand.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "renderer/cli/CommandLine.h"
#include "video/EncodeFrames.h"
#include "video/VideoError.h"

namespace ribfarm::video {
namespace {

struct EncodeArguments {
  std::vector<std::string> frames;
  std::string output, codec, container;
  VideoOptions options;
  bool force = false;
};

void runEncode(const EncodeArguments& a) {
  VideoOptions options = a.options;
  if (!a.codec.empty()) options.codec = *parseCodec(a.codec);
  if (!a.container.empty()) options.container = *parseContainer(a.container);
  std::error_code ec;
  if (!a.force && std::filesystem::exists(a.output, ec)) {
    std::fprintf(stderr, "ribfarm encode: %s exists; give --force to overwrite it\n", a.output.c_str());
    throw CLI::RuntimeError(cli::kExitUsage);
  }
  try {
    EncodeResult r = encodeFrames(a.frames, a.output, options);
    std::printf("%s: %d frame%s, %dx%d, %s in %s, %g fps\n", a.output.c_str(), r.frames, r.frames == 1 ? "" : "s",
                r.codedWidth, r.codedHeight,
                std::string(codecName(r.format.codec)).c_str(), std::string(containerName(r.format.container)).c_str(), options.fps);
  } catch (const VideoError& e) {
    std::fprintf(stderr, "ribfarm encode: %s\n", e.what());
    throw CLI::RuntimeError(cli::kExitFailed);
  }
}

}  // namespace

CLI::App* addEncodeCommand(CLI::App& app) {
  auto args = std::make_shared<EncodeArguments>();
  CLI::App* cmd = app.add_subcommand("encode", "assemble frame images into a video (MP4/H.264, AVI/MJPEG, lossless FFV1)");
  cmd->add_option("frames", args->frames, "frame images, in video order")->required();
  cmd->add_option("-o,--output", args->output, "video file; .mp4, .avi or .mkv picks the container")->required();
  cmd->add_option("--fps", args->options.fps, "frames per second")->check(CLI::Range(0.001, 1000.0))->capture_default_str();
  cmd->add_option("--crf", args->options.crf, "H.264 constant rate factor, 0 (lossless) .. 51")->check(CLI::Range(0, 51))->capture_default_str();
  cmd->add_option("--preset", args->options.preset, "x264 preset, ultrafast .. veryslow")->capture_default_str();
  cmd->add_option("--qscale", args->options.mjpegQscale, "MJPEG quantiser scale, 2 (best) .. 31")->check(CLI::Range(2, 31))->capture_default_str();
  auto codecCheck = CLI::Validator([](std::string& s) { return parseCodec(s) ? std::string() : "not h264, mjpeg or ffv1"; }, "h264|mjpeg|ffv1");
  auto containerCheck = CLI::Validator([](std::string& s) { return parseContainer(s) ? std::string() : "not mp4, avi or mkv"; }, "mp4|avi|mkv");
  cmd->add_option("--codec", args->codec, "codec (default: the container's, mp4: h264, avi: mjpeg, mkv: ffv1)")->check(codecCheck);
  cmd->add_option("--container", args->container, "container (default: from the output's extension)")->check(containerCheck);
  cmd->add_flag("-f,--force", args->force, "overwrite the output file if it exists");
  cmd->callback([args] { runEncode(*args); });
  return cmd;
}

}  // namespace ribfarm::video
