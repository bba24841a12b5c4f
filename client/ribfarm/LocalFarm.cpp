#include "LocalFarm.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "Coordinator.h"
#include "Worker.h"

namespace ribfarm::client {
namespace fs = std::filesystem;

namespace {

std::atomic<bool> childStop{false};
void onChildSignal(int) { childStop = true; }

// Runs `body` in a child process that ends when told (SIGTERM) or when its parent dies.
template <typename Body>
pid_t spawn(Body body) {
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("ribfarm run: cannot fork");
  if (pid > 0) return pid;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(1);
  std::signal(SIGTERM, onChildSignal);
  std::signal(SIGINT, SIG_IGN);  // Ctrl-C reaches the parent, which stops the children in order
  int code = 0;
  try {
    body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ribfarm run: %s\n", e.what());
    code = 1;
  }
  _exit(code);
}

}  // namespace

LocalFarm::LocalFarm(int workers, int threadsPerWorker, bool verbose) {
  char pattern[] = "/tmp/ribfarm-run-XXXXXX";
  if (!mkdtemp(pattern)) throw std::runtime_error("ribfarm run: cannot make a temporary directory");
  dir_ = pattern;
  endpoint_ = "ipc://" + dir_ + "/coordinator";
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = threadsPerWorker > 0 ? threadsPerWorker : std::max(1, cores / std::max(1, workers));

  server::CoordinatorSettings c;
  c.endpoint = endpoint_;
  c.stateDir = dir_ + "/state";
  c.verbose = verbose;
  children_.push_back(spawn([&] { server::Coordinator(c).run(childStop); }));
  for (int i = 0; i < workers; ++i) {
    worker::WorkerSettings w;
    w.coordinator = endpoint_;
    w.cacheDir = dir_ + "/worker-" + std::to_string(i);
    w.threads = threads;
    w.host = "local-" + std::to_string(i);
    w.verbose = verbose;
    children_.push_back(spawn([&] { worker::Worker(w).run(childStop); }));
  }
}

LocalFarm::~LocalFarm() {
  for (pid_t pid : children_) kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (pid_t pid : children_) {
    while (waitpid(pid, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

}  // namespace ribfarm::client
