#include "server/Metrics.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <vector>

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
  metric("ribfarm_produced_files_served_total", "counter",
         "Of the blobs served, files that earlier frames of their job wrote (frames read by frames).",
         c.producedFilesServed);
  metric("ribfarm_leader", "gauge", "1 while this coordinator leads (a lone one always does), 0 while it stands by.",
         c.leader);
  metric("ribfarm_leader_epoch", "gauge", "The leader lease's epoch this coordinator leads under (0: no lease).",
         c.leaderEpoch);
  metric("ribfarm_takeovers_total", "counter", "Leader leases this coordinator took over from another coordinator.",
         c.takeovers);
  return out;
}

namespace {

constexpr size_t kMaxConnections = 256;
constexpr auto kConnectionDeadline = std::chrono::seconds(2);
constexpr size_t kMaxRequestBytes = 8192;

std::string httpAnswer(const std::string& request, const FarmCounters& counters) {
  const std::string line = request.substr(0, request.find_first_of("\r\n"));
  std::string status = "200 OK", body;
  if (line.rfind("GET ", 0) != 0) status = "405 Method Not Allowed";
  else if (line.rfind("GET /metrics ", 0) != 0 && line != "GET /metrics") status = "404 Not Found";
  else body = prometheusText(counters);
  return "HTTP/1.1 " + status + "\r\nContent-Type: text/plain; version=0.0.4\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
}

}  // namespace

MetricsServer::MetricsServer(const std::string& host, int port, const FarmCounters& counters) : counters_(counters) {
  const std::string where = "metrics port " + host + ":" + std::to_string(port);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(uint16_t(port));
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1)
    throw std::runtime_error(where + ": \"" + host + "\" is not an IPv4 address");
  listenFd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (listenFd_ < 0) throw std::runtime_error(where + ": socket: " + std::strerror(errno));
  int one = 1;
  setsockopt(listenFd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (bind(listenFd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(listenFd_, 64) != 0) {
    const std::string why = std::strerror(errno);
    close(listenFd_);
    throw std::runtime_error(where + ": cannot bind: " + why);
  }
  socklen_t length = sizeof address;
  getsockname(listenFd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  thread_ = std::thread([this] { serve(); });
}

MetricsServer::~MetricsServer() {
  stop_ = true;
  thread_.join();
  close(listenFd_);
}

void MetricsServer::serve() {
  struct Connection {
    int fd = -1;
    std::string in, out;
    size_t sent = 0;
    std::chrono::steady_clock::time_point deadline;
  };
  std::deque<Connection> open;
  std::vector<pollfd> polled;
  while (!stop_) {
    polled.assign(1, pollfd{listenFd_, POLLIN, 0});
    for (const Connection& c : open) polled.push_back({c.fd, short(c.out.empty() ? POLLIN : POLLOUT), 0});
    poll(polled.data(), polled.size(), 100);
    const auto now = std::chrono::steady_clock::now();
    for (size_t i = 0; i < open.size(); ++i) {
      Connection& c = open[i];
      bool done = now > c.deadline;
      if (!done && polled[i + 1].revents) {
        if (c.out.empty()) {
          char buffer[4096];
          const ssize_t n = recv(c.fd, buffer, sizeof buffer, 0);
          if (n > 0) c.in.append(buffer, size_t(n));
          done = (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) || c.in.size() > kMaxRequestBytes;
          if (!done && (c.in.find("\r\n\r\n") != std::string::npos || c.in.find("\n\n") != std::string::npos))
            c.out = httpAnswer(c.in, counters_);
        }
        if (!c.out.empty()) {
          const ssize_t n = send(c.fd, c.out.data() + c.sent, c.out.size() - c.sent, MSG_NOSIGNAL);
          if (n > 0) c.sent += size_t(n);
          done = done || (n < 0 && errno != EAGAIN && errno != EINTR) || c.sent == c.out.size();
        }
      }
      if (done) {
        close(c.fd);
        c.fd = -1;
      }
    }
    std::erase_if(open, [](const Connection& c) { return c.fd < 0; });
    if (polled[0].revents & POLLIN)
      while (true) {
        const int fd = accept4(listenFd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
        if (fd < 0) break;
        if (open.size() >= kMaxConnections) {
          close(open.front().fd);
          open.pop_front();
        }
        open.push_back({fd, {}, {}, 0, now + kConnectionDeadline});
      }
  }
  for (Connection& c : open) close(c.fd);
}

}  // namespace ribfarm::server
