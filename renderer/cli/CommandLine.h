#pragma once
// What every ribfarm program's command line shares: the exit codes of docs/operations.md,
// and CLI11's parse errors mapped onto them (CLI11 exits with codes of its own, 105, 109,
// 114 ..., for what is bad usage to a user).
#include <CLI/CLI.hpp>

#include <optional>

namespace ribfarm::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;         // the work failed, or a request was refused
constexpr int kExitUsage = 2;          // bad options or input
constexpr int kExitUnreachable = 3;    // the coordinator did not answer
constexpr int kExitKeysRefused = 4;    // the coordinator's CURVE handshake refused this side's keys
constexpr int kExitCurveMismatch = 5;  // CURVE on one side only: the coordinator requires it, or talks plain
// A program stopped by a signal exits as a shell reports it: 130 for SIGINT, 143 for SIGTERM.
constexpr int exitForSignal(int signal) { return 128 + signal; }

// Parses the command line. nullopt: go on; otherwise the exit code, after CLI11 printed
// the help or the error: 0 for --help, a callback's CLI::RuntimeError code, else kExitUsage.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (code == 0 || dynamic_cast<const CLI::RuntimeError*>(&e)) return code;
    return kExitUsage;
  }
}

}  // namespace ribfarm::cli
