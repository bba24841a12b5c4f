#include "LocalFarm.h"

#include <sys/prctl.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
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

constexpr const char* kRunDirPrefix = "ribfarm-run-";

// Removes the run directories in `tmp` of farms whose process died without removing them
// (SIGKILL, a crash). A directory younger than a few seconds may belong to a farm that has
// not locked it yet, and is left.
void sweepAbandoned(const fs::path& tmp) {
  std::error_code ec;
  const auto oldEnough = fs::file_time_type::clock::now() - std::chrono::seconds(10);
  for (const fs::directory_entry& entry : fs::directory_iterator(tmp, ec)) {
    if (entry.path().filename().string().rfind(kRunDirPrefix, 0) != 0 || !entry.is_directory(ec)) continue;
    if (fs::last_write_time(entry.path() / "lock", ec) > oldEnough || ec) continue;
    if (auto lock = farm::DirectoryLock::ifAbandoned(entry.path().string())) fs::remove_all(entry.path(), ec);
  }
}

// A socket path longer than sockaddr_un takes would fail to bind with only "Invalid argument".
constexpr size_t kMaxSocketPath = sizeof(sockaddr_un::sun_path) - 1;

}  // namespace

LocalFarm::LocalFarm(int workers, int threadsPerWorker, bool verbose) {
  std::error_code ec;
  const fs::path tmp = fs::temp_directory_path(ec);
  if (ec) throw std::runtime_error("ribfarm run: no temporary directory ($TMPDIR): " + ec.message());
  sweepAbandoned(tmp);
  std::string pattern = (tmp / (std::string(kRunDirPrefix) + "XXXXXX")).string();
  const std::string socketName = "/coordinator";
  if (pattern.size() + socketName.size() > kMaxSocketPath)
    throw std::runtime_error("ribfarm run: $TMPDIR " + tmp.string() + " is too long for a socket path (at most " +
                             std::to_string(kMaxSocketPath - (pattern.size() - tmp.string().size()) - socketName.size()) +
                             " characters)");
  if (!mkdtemp(pattern.data()))
    throw std::runtime_error("ribfarm run: cannot make a directory in " + tmp.string() + ": " + std::strerror(errno));
  dir_ = pattern;
  lock_ = std::make_unique<farm::DirectoryLock>(dir_);
  endpoint_ = "ipc://" + dir_ + socketName;
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = threadsPerWorker > 0 ? threadsPerWorker : std::max(1, cores / std::max(1, workers));

  server::CoordinatorSettings c;
  c.endpoint = endpoint_;
  c.stateDir = dir_ + "/state";
  // The farm is this user's alone (its socket in a 0700 directory): it may write wherever the
  // user can, as ribrender would; jobs still never write over each other's files.
  c.outputRoots = {"/"};
  c.verbose = verbose;
  children_.push_back(spawn([&] { server::Coordinator(c).run(childStop); }));
  // The job is submitted at once: until the coordinator's socket is there, a request would
  // find nothing listening (and say so after 1.5 s).
  for (int i = 0; i < 3000 && !fs::exists(dir_ + socketName); ++i) {
    siginfo_t ended{};  // looked at, not reaped: the destructor does that
    if (waitid(P_PID, id_t(children_.back()), &ended, WEXITED | WNOHANG | WNOWAIT) != 0 || ended.si_pid != 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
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
  lock_.reset();
}

}  // namespace ribfarm::client
