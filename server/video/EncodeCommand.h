#pragma once
// The `encode` subcommand of the ribfarm command line:
//   encode FRAMES... -o FILE [--fps N] [--crf N] [--preset P] [--codec h264|mjpeg|ffv1]
//          [--container mp4|avi|mkv] [--qscale N]
// Its callback encodes the frames and, on failure, prints the error and ends the parse with
// CLI::RuntimeError(1), so the caller's `catch (const CLI::ParseError& e) { return app.exit(e); }`
// (or CLI11_PARSE) returns 1.
#include <CLI/CLI.hpp>

namespace ribfarm::video {

CLI::App* addEncodeCommand(CLI::App& app);

}  // namespace ribfarm::video
