// A simulated fleet (bench/support/SimulatedFleet.h: N worker connections speaking the real
// protocol, answering offers at once as no-ops) against a real ribfarm-coordinator process on
// loopback TCP. For each N it measures the coordinator's heartbeat load with the fleet idle
// (its CPU %, messages per second both ways) and its dispatch rate on a no-op job (tasks per
// second, CPU %), and how many of its own heartbeats the fleet sent late, so a stall is
// attributable. Measured, not asserted; see docs/scaling.md.
//   bench_fleet_sim [--workers 100,500,2000] [--idle-seconds 5] [--tasks-per-worker 20]
//                   [--fleet-threads 4] [--coordinator PATH]
#include <CLI/CLI.hpp>
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <thread>
#include <zmq.hpp>

#include "bench/support/ProcessCpu.h"
#include "bench/support/SimulatedFleet.h"
#include "client/farmclient/FarmClient.h"
#include "proto/Wire.h"

namespace fs = std::filesystem;
namespace v1 = ribfarm::v1;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

using ribfarm::bench::cpuSeconds;

namespace {

// A loopback port no one listens on now: other farms on the machine (tests, other benches)
// must not answer this fleet.
int freeLoopbackPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0)
    throw std::runtime_error(std::string("no free loopback port: ") + std::strerror(errno));
  close(fd);
  return ntohs(address.sin_port);
}

pid_t startCoordinator(const std::string& program, const std::string& endpoint, const std::string& state) {
  pid_t pid = fork();
  if (pid == 0) {
    int null = open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    execl(program.c_str(), program.c_str(), "--listen", endpoint.c_str(), "--state", state.c_str(),
          "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_fleet_sim: coordinator heartbeat load and dispatch rate against a simulated fleet"};
  std::vector<int> sizes{100, 500, 2000};
  double idleSeconds = 5;
  int tasksPerWorker = 20;
  int fleetThreads = 4;
  std::string coordinatorProgram = RIBFARM_COORDINATOR_BIN;
  app.add_option("--workers", sizes, "fleet sizes")->delimiter(',');
  app.add_option("--idle-seconds", idleSeconds, "how long the idle fleet is measured")->check(CLI::PositiveNumber);
  app.add_option("--tasks-per-worker", tasksPerWorker, "no-op tasks per simulated worker")->check(CLI::PositiveNumber);
  app.add_option("--fleet-threads", fleetThreads, "threads serving the simulated workers")->check(CLI::PositiveNumber);
  app.add_option("--coordinator", coordinatorProgram, "the ribfarm-coordinator to measure")->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);

  // Each connection is a socket and a mailbox on both sides.
  rlimit files{};
  getrlimit(RLIMIT_NOFILE, &files);
  files.rlim_cur = files.rlim_max;
  setrlimit(RLIMIT_NOFILE, &files);

  // CPU % is of one core; "fleet CPU%" is this process, the simulated workers' side. "late
  // beats": the fleet's heartbeats sent over half an interval late, of all it sent for this N;
  // "reconnects": workers the coordinator gave up on that said hello again.
  std::printf("%8s | %12s %10s %10s | %10s %12s %10s %8s %10s | %12s %8s %10s\n", "workers", "idle msg/s", "idle CPU%",
              "join s", "tasks", "dispatch/s", "busy CPU%", "msg/s", "fleet CPU%", "late beats", "late s", "reconnects");
  for (int n : sizes) {
    const std::string dir = "/tmp/ribfarm-bench-fleet-" + std::to_string(getpid());
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string endpoint = "tcp://127.0.0.1:" + std::to_string(freeLoopbackPort());
    const pid_t coordinator = startCoordinator(coordinatorProgram, endpoint, dir + "/state");
    zmq::context_t context(2);
    context.set(zmq::ctxopt::max_sockets, n + 64);
    ribfarm::farmclient::FarmClient client(endpoint, 30s);

    const auto joinStart = Clock::now();
    ribfarm::bench::SimulatedFleet fleet(context, endpoint, n, fleetThreads);
    int joined = 0;
    // Joined: the coordinator has written to it (a heartbeat goes only to a session), as the
    // fleet sees it without asking the coordinator, whose listing of thousands would be timed too.
    while (joined < n && Clock::now() - joinStart < 120s) {
      std::this_thread::sleep_for(20ms);
      joined = int(fleet.counts().joined);
    }
    const double joinSeconds = std::chrono::duration<double>(Clock::now() - joinStart).count();
    if (int status = 0; waitpid(coordinator, &status, WNOHANG) == coordinator) {
      std::fprintf(stderr, "bench_fleet_sim: %s ended at start (status %d) on %s\n", coordinatorProgram.c_str(), status,
                   endpoint.c_str());
      return 1;
    }

    // Idle: heartbeats only.
    ribfarm::bench::FleetCounts before = fleet.counts();
    double cpu0 = cpuSeconds(coordinator);
    auto t0 = Clock::now();
    std::this_thread::sleep_for(std::chrono::milliseconds(int(idleSeconds * 1000)));
    double idleWall = std::chrono::duration<double>(Clock::now() - t0).count();
    ribfarm::bench::FleetCounts after = fleet.counts();
    const double idleMessages = double(after.sent - before.sent + after.received - before.received) / idleWall;
    const double idleCpu = 100 * (cpuSeconds(coordinator) - cpu0) / idleWall;

    // Busy: a no-op job of frames of 10x10 tiles.
    const int frames = std::max(1, n * tasksPerWorker / 100);
    std::ostringstream rib;
    rib << "Format 640 480 1\n";
    for (int f = 1; f <= frames; ++f) rib << "FrameBegin " << f << "\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n";
    v1::JobSubmit job;
    job.set_name("fleet");
    job.set_rib(rib.str());
    job.set_buckets("10x10");
    job.set_noop(true);
    job.set_out_dir(dir + "/out");
    before = fleet.counts();
    cpu0 = cpuSeconds(coordinator);
    const double fleetCpu0 = cpuSeconds(getpid());
    t0 = Clock::now();
    auto reply = client.submit(job);
    int tasks = 0;
    bool done = false;
    while (reply && reply->error().empty() && !done && Clock::now() - t0 < 300s) {
      std::this_thread::sleep_for(100ms);
      if (auto list = client.jobs(reply->job_id()); list && list->jobs_size()) {
        tasks = list->jobs(0).tasks_done();
        done = list->jobs(0).state() == "done";
      }
    }
    const double busyWall = std::chrono::duration<double>(Clock::now() - t0).count();
    const double busyCpu = 100 * (cpuSeconds(coordinator) - cpu0) / busyWall;
    const double fleetCpu = 100 * (cpuSeconds(getpid()) - fleetCpu0) / busyWall;
    after = fleet.counts();
    const double busyMessages = double(after.sent - before.sent + after.received - before.received) / busyWall;
    const std::string late = std::to_string(after.lateBeats) + "/" + std::to_string(after.beats);
    std::printf("%8d | %12.0f %10.1f %10.1f | %10d %12.0f %10.1f %8.0f %10.1f | %12s %8.2f %10llu%s\n", joined,
                idleMessages, idleCpu, joinSeconds, tasks, tasks / busyWall, busyCpu, busyMessages, fleetCpu,
                late.c_str(), after.latestBeatSeconds, static_cast<unsigned long long>(after.reconnects),
                done ? "" : "  (job did not finish)");
    std::fflush(stdout);
    kill(coordinator, SIGTERM);
    waitpid(coordinator, nullptr, 0);
    fs::remove_all(dir);
  }
  return 0;
}
