// ribfarm-worker: renders tasks for a ribfarm coordinator.
//   ribfarm-worker [--coordinator tcp://HOST:7370] [--cache DIR] [--cache-mb N] [--threads N] [--slots N]
//                  [--coordinator-key FILE.pub --key FILE.key]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "proto/Endpoint.h"
#include "renderer/cli/CommandLine.h"
#include "renderer/cli/StopSignals.h"
#include "worker/CrashRecord.h"
#include "worker/Worker.h"

int main(int argc, char** argv) {
  CLI::App app{"ribfarm-worker: renders tasks for a ribfarm coordinator"};
  ribfarm::worker::WorkerSettings settings;
  uint64_t cacheMb = settings.cacheBytes >> 20;
  bool quiet = false;
  app.add_option("-c,--coordinator", settings.coordinator,
                 "the coordinator's ZeroMQ endpoint, or several coordinators' A,B of which one leads")
      ->transform(ribfarm::proto::endpointListOption())
      ->capture_default_str();
  app.add_option("--cache", settings.cacheDir, "blob cache directory, kept across restarts")->capture_default_str();
  app.add_option("--cache-mb", cacheMb, "blob cache size bound in MiB")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("-t,--threads", settings.threads, "render threads (0: every core)")->check(CLI::NonNegativeNumber);
  app.add_option("--slots", settings.slots, "tasks taken at once")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--name", settings.host, "name reported to the coordinator (default: host:pid)");
  app.add_flag("-q,--quiet", quiet, "log nothing but errors");
  std::string coordinatorKey, ownKey;
  app.add_option("--coordinator-key", coordinatorKey, "the coordinator's CURVE public key file: talk CURVE");
  app.add_option("--key", ownKey, "this worker's CURVE secret key file (its public key must be authorised)");
  app.set_config("--config", "", "a file of these options, one \"name = value\" a line (TOML or INI)");
  if (auto code = ribfarm::cli::parse(app, argc, argv)) return *code;
  if (coordinatorKey.empty() != ownKey.empty()) {
    std::fprintf(stderr, "ribfarm-worker: --coordinator-key and --key go together\n");
    return ribfarm::cli::kExitUsage;
  }
  if (!coordinatorKey.empty()) {
    std::string error;
    settings.curve = ribfarm::proto::loadCurveClientKeys(coordinatorKey, ownKey, error);
    if (!settings.curve) {
      std::fprintf(stderr, "ribfarm-worker: %s\n", error.c_str());
      return ribfarm::cli::kExitUsage;
    }
  }
  settings.cacheBytes = cacheMb << 20;
  settings.verbose = !quiet;
  const std::atomic<bool>& stopRequested = ribfarm::cli::stopOnSignals();
  try {
    // A render that kills this process leaves its task's lease here for the next one to report.
    std::filesystem::create_directories(settings.cacheDir);
    ribfarm::worker::installCrashRecorder(std::filesystem::absolute(settings.cacheDir).string() + "/crashed-task");
    ribfarm::worker::Worker worker(settings);
    worker.run(stopRequested);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ribfarm-worker: %s\n", e.what());
    return ribfarm::cli::kExitFailed;
  }
  return ribfarm::cli::kExitOk;
}
