// ribfarm-encode: the `ribfarm encode` subcommand on its own, for scripts and tests.
//   ribfarm-encode encode FRAMES... -o FILE [--fps N] [--crf N] [--preset P] [--codec C] [--force]
#include <CLI/CLI.hpp>

#include "renderer/cli/CommandLine.h"
#include "video/EncodeCommand.h"

int main(int argc, char** argv) {
  CLI::App app{"ribfarm-encode: assemble rendered frames into a video"};
  ribfarm::video::addEncodeCommand(app);
  app.require_subcommand(1);
  if (auto code = ribfarm::cli::parse(app, argc, argv)) return *code;
  return ribfarm::cli::kExitOk;
}
