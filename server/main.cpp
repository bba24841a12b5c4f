// ribfarm-coordinator: the farm's coordinator daemon. Workers and clients connect to its
// ZeroMQ endpoint; its state directory keeps every job across restarts.
//   ribfarm-coordinator [--listen tcp://127.0.0.1:7370] [--state DIR] [--retries N]
//                       [--rib-port PORT [--rib-host ADDR] [--stream-out DIR]]
//                       [--metrics-port PORT [--metrics-host ADDR]] [--quiet]
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>

#include "Coordinator.h"

namespace {
std::atomic<bool> stopRequested{false};
void onSignal(int) { stopRequested = true; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ribfarm-coordinator: the ribfarm render farm's coordinator"};
  ribfarm::server::CoordinatorSettings settings;
  bool quiet = false;
  app.add_option("-l,--listen", settings.endpoint, "ZeroMQ endpoint to bind (workers and clients)")->capture_default_str();
  app.add_option("-s,--state", settings.stateDir, "state directory (SQLite database, blobs, tiles)")->capture_default_str();
  app.add_option("--retries", settings.retries, "attempts per task after the first")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--rib-port", settings.ribPort, "plain TCP port for raw RIB streams, one job each (off unless given; 0: any)");
  app.add_option("--rib-host", settings.ribHost, "address the RIB port binds")->capture_default_str();
  app.add_option("--stream-out", settings.streamOutDir, "output directory of jobs from the RIB port")->capture_default_str();
  app.add_option("--metrics-port", settings.metricsPort, "HTTP port for Prometheus metrics at /metrics (off unless given; 0: any)");
  app.add_option("--metrics-host", settings.metricsHost, "address the metrics port binds")->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "log nothing but errors");
  CLI11_PARSE(app, argc, argv);
  settings.verbose = !quiet;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    ribfarm::server::Coordinator coordinator(settings);
    if (!quiet) std::fprintf(stderr, "ribfarm-coordinator: listening on %s, state in %s\n", coordinator.endpoint().c_str(), settings.stateDir.c_str());
    if (!quiet && coordinator.metricsPort()) std::fprintf(stderr, "ribfarm-coordinator: metrics on http://%s:%d/metrics\n", settings.metricsHost.c_str(), coordinator.metricsPort());
    if (!quiet && coordinator.ribPort()) std::fprintf(stderr, "ribfarm-coordinator: raw RIB on %s:%d\n", settings.ribHost.c_str(), coordinator.ribPort());
    coordinator.run(stopRequested);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ribfarm-coordinator: %s\n", e.what());
    return 1;
  }
  return 0;
}
