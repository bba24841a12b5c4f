#pragma once
// The `encode` subcommand of the ribfarm command line:
//   encode FRAMES... -o FILE [--fps N] [--crf N] [--preset P] [--codec h264|mjpeg|ffv1]
//          [--container mp4|avi|mkv] [--qscale N] [--force]
// Its callback encodes the frames and, on failure, prints the error and ends the parse with
// CLI::RuntimeError: 1 when the video failed, 2 for an existing output without --force; the
// caller's cli::parse (or `app.exit(e)`) returns that code.
#include <CLI/CLI.hpp>

namespace ribfarm::video {

CLI::App* addEncodeCommand(CLI::App& app);

}  // namespace ribfarm::video
