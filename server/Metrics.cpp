#include "Metrics.h"

#include <httplib.h>

#include <stdexcept>

namespace ribfarm::server {

std::string prometheusText(const FarmCounters& c) {
  std::string out;
  auto metric = [&](const char* name, const char* type, const char* help, uint64_t value) {
    out.append("# HELP ").append(name).append(" ").append(help).append("\n");
    out.append("# TYPE ").append(name).append(" ").append(type).append("\n");
    out.append(name).append(" ").append(std::to_string(value)).append("\n");
  };
  metric("ribfarm_tasks_pending", "gauge", "Tasks waiting for a worker (queue depth).", c.pendingTasks);
  metric("ribfarm_tasks_running", "gauge", "Tasks leased to workers.", c.runningTasks);
  metric("ribfarm_workers", "gauge", "Workers connected.", c.workers);
  metric("ribfarm_jobs_in_memory", "gauge", "Jobs the coordinator holds in memory (finished ones stay in SQLite only).",
         c.jobsInMemory);
  metric("ribfarm_tasks_in_memory", "gauge", "Tasks the coordinator holds in memory.", c.tasksInMemory);
  metric("ribfarm_jobs_submitted_total", "counter", "Jobs submitted.", c.jobsSubmitted);
  metric("ribfarm_tasks_dispatched_total", "counter", "Task leases handed out.", c.tasksDispatched);
  metric("ribfarm_tasks_done_total", "counter", "Task results accepted.", c.tasksDone);
  metric("ribfarm_tasks_failed_total", "counter", "Task attempts that failed (errors and lost workers).", c.tasksFailed);
  metric("ribfarm_results_rejected_total", "counter", "Results from expired or superseded leases.", c.resultsRejected);
  metric("ribfarm_workers_lost_total", "counter", "Workers given up on after missed heartbeats.", c.workersLost);
  metric("ribfarm_blobs_served_total", "counter", "Blobs sent to workers (their cache misses).", c.blobsServed);
  metric("ribfarm_blob_bytes_shipped_total", "counter", "Bytes of blobs sent to workers.", c.blobBytesShipped);
  return out;
}

MetricsServer::MetricsServer(const std::string& host, int port, const FarmCounters& counters)
    : server_(std::make_unique<httplib::Server>()) {
  server_->Get("/metrics", [&counters](const httplib::Request&, httplib::Response& response) {
    response.set_content(prometheusText(counters), "text/plain; version=0.0.4");
  });
  port_ = port == 0 ? server_->bind_to_any_port(host) : (server_->bind_to_port(host, port) ? port : -1);
  if (port_ < 0) throw std::runtime_error("metrics port " + host + ":" + std::to_string(port) + ": cannot bind");
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

MetricsServer::~MetricsServer() {
  server_->stop();
  thread_.join();
}

}  // namespace ribfarm::server
