#include "server/CoordinatorReplica.h"

#include <cstdio>
#include <thread>

#include "server/StandbyEndpoint.h"

namespace ribfarm::server {

CoordinatorReplica::CoordinatorReplica(CoordinatorSettings settings, std::string advertised,
                                       std::function<LeadingTerm(Coordinator&)> leading)
    : settings_(std::move(settings)), advertised_(std::move(advertised)), leading_(std::move(leading)) {}

void CoordinatorReplica::log(const std::string& line) const {
  if (settings_.verbose) std::fprintf(stderr, "ribfarm-coordinator: %s\n", line.c_str());
}

void CoordinatorReplica::standBy(LeaderLease& lease, const std::atomic<bool>& stop) {
  const auto logLine = [this](const std::string& l) { log(l); };
  std::unique_ptr<StandbyEndpoint> endpoint;
  std::unique_ptr<MetricsServer> metrics;
  // A coordinator that leads at once (no other does) does not stand by first.
  while (!stop.load() && !lease.looked()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  while (!stop.load() && !lease.epoch()) {
    standbyCounters_.takeovers = lease.takeovers();
    if (endpoint) {
      endpoint->serve(lease.leader(), std::chrono::milliseconds(100));
      continue;
    }
    // The endpoint (and the metrics port) were the leader's a moment ago: free again once its
    // sockets have closed.
    try {
      endpoint = std::make_unique<StandbyEndpoint>(settings_.endpoint, settings_.curve, logLine);
      if (settings_.metricsPort >= 0)
        metrics = std::make_unique<MetricsServer>(settings_.metricsHost, settings_.metricsPort, standbyCounters_);
      log("listening on " + settings_.endpoint + " as a standby");
      if (metrics)
        log("metrics on http://" + settings_.metricsHost + ":" + std::to_string(metrics->port()) + "/metrics");
    } catch (const std::exception& e) {
      endpoint.reset();
      log("standby: " + std::string(e.what()) + "; trying again in a second");
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
}

void CoordinatorReplica::run(const std::atomic<bool>& stop) {
  LeaderLease lease(settings_.stateDatabase, advertised_, [this](const std::string& l) { log(l); }, settings_.lease);
  while (!stop.load()) {
    standBy(lease, stop);
    const uint64_t epoch = lease.epoch();
    if (stop.load() || !epoch) break;
    try {
      Coordinator coordinator(settings_, &lease);
      log("leading (epoch " + std::to_string(epoch) + ")");
      const LeadingTerm term = leading_(coordinator);
      coordinator.run(stop);
      if (!stop.load()) log("stops leading (epoch " + std::to_string(epoch) + "): the leader lease is no longer held");
    } catch (const std::exception& e) {
      // The state database failed or another coordinator took over: a standby again, and
      // leading again, from what the database holds, once this one holds the lease again.
      log("stops leading: " + std::string(e.what()));
    }
    lease.stepDown(epoch);
  }
}

}  // namespace ribfarm::server
