#pragma once
// The coordinator's Prometheus metrics: counters its loop keeps (atomics, so the HTTP
// thread reads them without a lock) and a small HTTP server answering GET /metrics with them
// in the Prometheus text format. One thread polls every connection; each has 2 s from its
// accept to send its request and take the answer, and at most 256 are open (the oldest goes
// first), so slow or idle connections cannot keep the answer from others.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace ribfarm::server {

struct FarmCounters {
  std::atomic<uint64_t> pendingTasks{0}, runningTasks{0}, workers{0};  // gauges
  std::atomic<uint64_t> jobsInMemory{0}, tasksInMemory{0};  // unfinished, or finished this turn
  std::atomic<uint64_t> jobsSubmitted{0}, tasksDispatched{0}, tasksDone{0}, tasksFailed{0};
  std::atomic<uint64_t> resultsRejected{0}, workersLost{0}, blobsServed{0}, blobBytesShipped{0};
  std::atomic<uint64_t> producedFilesServed{0};  // of blobsServed: files earlier frames of the job wrote
  // Coordinators on one PostgreSQL database (LeaderLease.h): 1 while this one leads, the
  // lease's epoch then, and the leases it took over from another coordinator.
  std::atomic<uint64_t> leader{0}, leaderEpoch{0}, takeovers{0};
};

std::string prometheusText(const FarmCounters& c);

class MetricsServer {
 public:
  // Serves on host:port (0: a port the system picks). Throws std::runtime_error.
  MetricsServer(const std::string& host, int port, const FarmCounters& counters);
  ~MetricsServer();
  int port() const { return port_; }

 private:
  void serve();

  const FarmCounters& counters_;
  int listenFd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ribfarm::server
