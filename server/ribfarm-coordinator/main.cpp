// ribfarm-coordinator: the farm's coordinator daemon. Workers and clients connect to its
// ZeroMQ endpoint; its state directory keeps every job across restarts.
//   ribfarm-coordinator [--listen tcp://127.0.0.1:7370] [--state DIR|postgresql://... [--state-files DIR] [--advertise E]
//                        [--lease-renew-seconds 1 --lease-expiry-seconds 5 --lease-lead-seconds 3]]
//                       [--retries N]
//                       [--output-root DIR...] [--rib-port PORT [--rib-host ADDR] [--stream-out DIR]]
//                       [--metrics-port PORT [--metrics-host ADDR]] [--quiet]
//                       [--http-port PORT [--http-host ADDR] [--http-token-file FILE] [--http-cert PEM --http-key PEM]]
//                       [--curve-key FILE --authorized-keys DIR|FILE...] [--allow-plain]
//                       [--rib-allow CIDR...] [--rib-token-file FILE] [--max-...] [--config FILE]
#include <cmath>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "proto/Endpoint.h"
#include "renderer/cli/CommandLine.h"
#include "renderer/cli/StopSignals.h"
#include "renderer/imageio/ImageModule.h"
#include "server/Coordinator.h"
#include "server/web/WebServer.h"
#ifdef RIBFARM_POSTGRESQL
#include "server/CoordinatorReplica.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{"ribfarm-coordinator: the ribfarm render farm's coordinator"};
  ribfarm::server::CoordinatorSettings settings;
  bool quiet = false;
  app.add_option("-l,--listen", settings.endpoint, "ZeroMQ endpoint to bind (workers and clients)")
      ->transform(ribfarm::proto::endpointOption())
      ->capture_default_str();
  std::string state = settings.stateDir, stateFiles;
  app.add_option("-s,--state", state, "state directory (SQLite database, blobs, tiles), or a postgresql:// URI: the "
                                      "database on a PostgreSQL server")->capture_default_str();
  app.add_option("--state-files", stateFiles, "with --state a postgresql:// URI: the directory of blobs and tiles "
                                              "(default: " + settings.stateDir + ")");
  std::string advertise;
  app.add_option("--advertise", advertise, "with --state postgresql://: the endpoint standby coordinators on the database "
                                           "send workers and clients to while this one leads (default: --listen)")
      ->transform(ribfarm::proto::endpointOption());
  // The leader lease's times, in seconds (LeaseTimings.h).
  double leaseRenew = 1, leaseExpiry = 5, leaseLead = 3;
  app.add_option("--lease-renew-seconds", leaseRenew, "with --state postgresql://: how often the leader renews its lease")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--lease-expiry-seconds", leaseExpiry, "with --state postgresql://: how long a renewal holds the lease "
                                                        "(the database's clock); a standby takes it once it lapses")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--lease-lead-seconds", leaseLead, "with --state postgresql://: how long after sending its last renewal "
                                                    "that succeeded the leader goes on leading (below the expiry)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--retries", settings.retries, "attempts per task after the first")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--rib-port", settings.ribPort, "plain TCP port for raw RIB streams, one job each (off unless given; 0: any)");
  app.add_option("--rib-host", settings.ribHost, "address the RIB port binds")->capture_default_str();
  app.add_option("--output-root", settings.outputRoots,
                 "a directory jobs may write in (repeatable; a relative --out lies in the first; default: --stream-out, else the working directory)");
  app.add_option("--stream-out", settings.streamOutDir, "output directory of jobs from the RIB port (default: the first --output-root)");
  app.add_option("--metrics-port", settings.metricsPort, "HTTP port for Prometheus metrics at /metrics (off unless given; 0: any)");
  app.add_option("--metrics-host", settings.metricsHost, "address the metrics port binds")->capture_default_str();
  ribfarm::web::WebSettings web;
  app.add_option("--http-port", web.port, "HTTP port of the web monitor and its JSON API (docs/api.md; off unless given; 0: any)");
  app.add_option("--http-host", web.host, "address the web monitor binds (beyond loopback it needs --http-token-file)")
      ->capture_default_str();
  app.add_option("--http-token-file", web.tokenFile, "a file whose first line is the token the web monitor asks for");
  app.add_option("--http-cert", web.certFile, "the web monitor's TLS certificate (PEM): HTTPS");
  app.add_option("--http-key", web.keyFile, "the private key of --http-cert (PEM)");
  app.add_flag("-q,--quiet", quiet, "log nothing but errors");
  auto& curve = settings.curve;
  app.add_option("--curve-key", curve.secretKeyFile, "this coordinator's CURVE secret key file (ribfarm keygen)");
  app.add_option("--authorized-keys", curve.authorizedKeys, "worker and client public keys: *.pub files in a directory, or key files");
  app.add_flag("--allow-plain", curve.allowPlain, "no CURVE on an endpoint other hosts reach (private test networks only)");
  std::vector<std::string> ribAllow;
  std::string ribTokenFile;
  int ribConnections = settings.ribAccess.maxConnections, ribIdle = settings.ribAccess.idleSeconds;
  app.add_option("--rib-allow", ribAllow, "IPv4 networks (CIDR) that may send to the RIB port (default: loopback only)");
  app.add_option("--rib-token-file", ribTokenFile, "a file holding the token a \"##ribfarm-token TOKEN\" first line must give");
  app.add_option("--rib-max-connections", ribConnections, "RIB streams read at once")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--rib-idle-seconds", ribIdle, "a silent RIB stream is cut off after this")->check(CLI::PositiveNumber)->capture_default_str();
  int ribMinRate = settings.ribAccess.minBytesPerSecond;
  app.add_option("--rib-min-rate", ribMinRate, "bytes a second a RIB stream must average from its 10th second on (0: no minimum)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  auto& limits = settings.limits;
  app.add_option("--max-rib-bytes", limits.ribBytes, "a job's RIB and attached files together")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-resolution", limits.resolution, "pixels on either side of a frame")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-frames", limits.frames, "frames of a job")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-tasks", limits.tasks, "tasks (buckets of every frame) of a job")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-task-seconds", limits.taskSeconds, "wall time of one task attempt")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-task-memory", limits.taskMemoryBytes, "bytes a worker's memory may grow by for one task")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-blob-store-bytes", limits.blobStoreBytes, "the blobs (RIBs, files) of every unfinished job together")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.set_config("--config", "", "a file of these options, one \"name = value\" a line (TOML or INI)");
  if (auto code = ribfarm::cli::parse(app, argc, argv)) return *code;
  if (ribfarm::server::isDatabaseUri(state)) {
    settings.stateDatabase = state;
    if (!stateFiles.empty()) settings.stateDir = stateFiles;
  } else if (!stateFiles.empty()) {
    std::fprintf(stderr, "ribfarm-coordinator: --state-files is for a --state postgresql:// URI; the state directory "
                         "%s holds its files\n", state.c_str());
    return ribfarm::cli::kExitUsage;
  } else {
    settings.stateDir = state;
  }
  const auto ms = [](double seconds) { return std::chrono::milliseconds(std::llround(seconds * 1000)); };
  settings.lease = {ms(leaseRenew), ms(leaseExpiry), ms(leaseLead)};
  if (std::string problem = settings.lease.problem(); !problem.empty()) {
    std::fprintf(stderr, "ribfarm-coordinator: %s\n", problem.c_str());
    return ribfarm::cli::kExitUsage;
  }
  std::string accessError;
  auto access = ribfarm::server::RibPortAccess::make(ribAllow, ribTokenFile, ribConnections, ribIdle, accessError);
  if (!access) {
    std::fprintf(stderr, "ribfarm-coordinator: %s\n", accessError.c_str());
    return ribfarm::cli::kExitUsage;
  }
  settings.ribAccess = *access;
  std::string webError;
  ribfarm::web::webToken(web, webError);
  if (!webError.empty()) {
    std::fprintf(stderr, "ribfarm-coordinator: %s\n", webError.c_str());
    return ribfarm::cli::kExitUsage;
  }
  web.cacheDir = settings.stateDir + "/thumbnails";
  settings.ribAccess.minBytesPerSecond = ribMinRate;
  settings.verbose = !quiet;
  const std::atomic<bool>& stopRequested = ribfarm::cli::stopOnSignals();
  // The coordinator writes every frame: the image library is loaded before it takes work, not
  // in its loop when the first frame is done (seconds on a loaded host).
  ribfarm::imageio::imageLibrary();
  // Says where a coordinator listens and starts its web monitor, which lives as long as what
  // it returns (after the coordinator, whose context it uses; with the leader, on PostgreSQL).
  const auto announce = [&](ribfarm::server::Coordinator& coordinator) -> std::shared_ptr<void> {
    if (!quiet) std::fprintf(stderr, "ribfarm-coordinator: listening on %s, state in %s\n", coordinator.endpoint().c_str(), coordinator.stateName().c_str());
    if (!quiet && coordinator.metricsPort()) std::fprintf(stderr, "ribfarm-coordinator: metrics on http://%s:%d/metrics\n", settings.metricsHost.c_str(), coordinator.metricsPort());
    std::shared_ptr<ribfarm::web::WebServer> monitor;
    if (web.port >= 0)
      monitor = std::make_shared<ribfarm::web::WebServer>(web, coordinator.context(), ribfarm::server::Coordinator::kInprocEndpoint,
                                                          coordinator.inprocPeers());
    if (!quiet && monitor)
      std::fprintf(stderr, "ribfarm-coordinator: web monitor on %s://%s:%d/\n", monitor->tls() ? "https" : "http",
                   web.host.c_str(), monitor->port());
    if (!quiet && coordinator.ribPort()) std::fprintf(stderr, "ribfarm-coordinator: raw RIB on %s:%d\n", settings.ribHost.c_str(), coordinator.ribPort());
    return monitor;
  };
  try {
#ifdef RIBFARM_POSTGRESQL
    // On PostgreSQL several coordinators may share the database: the one holding the leader
    // lease leads, the others stand by (CoordinatorReplica.h).
    if (!settings.stateDatabase.empty()) {
      ribfarm::server::CoordinatorReplica(settings, advertise.empty() ? settings.endpoint : advertise, announce)
          .run(stopRequested);
      return ribfarm::cli::kExitOk;
    }
#endif
    if (!advertise.empty()) {
      std::fprintf(stderr, "ribfarm-coordinator: --advertise is for coordinators sharing a --state postgresql:// database\n");
      return ribfarm::cli::kExitUsage;
    }
    ribfarm::server::Coordinator coordinator(settings);
    const auto monitor = announce(coordinator);
    coordinator.run(stopRequested);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ribfarm-coordinator: %s\n", e.what());
    return ribfarm::cli::kExitFailed;
  }
  return ribfarm::cli::kExitOk;
}
