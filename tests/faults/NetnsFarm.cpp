#include "tests/faults/NetnsFarm.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <thread>

#include "farm/BlobHash.h"
#include "proto/Wire.h"
#include "tests/faults/FarmCommands.h"
#include "tests/support/farm/FarmHarness.h"
#ifdef RIBFARM_POSTGRESQL
#include "tests/support/postgres/PostgresServer.h"
#else
namespace ribfarm::test {
class PostgresServer {};  // a farm of one coordinator only
}  // namespace ribfarm::test
#endif

namespace ribfarm::faults {
namespace fs = std::filesystem;

namespace {

std::string scratchDir() {
  static int runs = 0;
  return "/tmp/" + NetnsTopology::runPrefix() + "-farm" + std::to_string(runs++);
}

// `dir`, with nothing in it left from an earlier run.
const std::string& emptied(const std::string& dir) {
  fs::remove_all(dir);
  return dir;
}

}  // namespace

NetnsFarm::NetnsFarm(int workers, int coordinators)
    : net_((NetnsTopology::sweepStale(), workers)),
      dir_(scratchDir()),
      stateDir_(dir_ + "/state"),
      keys_(emptied(dir_) + "/keys"),
      coordinators_(size_t(coordinators), 0),
      workers_(size_t(workers), 0) {
  if (coordinators > 1) {
#ifdef RIBFARM_POSTGRESQL
    for (int k = 0; k < coordinators; ++k) net_.addCoordinatorHost();
    net_.addDatabaseHost();
    std::string why;
    postgres_ = test::PostgresServer::startOwn(why, {net_.databaseHost(), net_.databaseAddresses()});
    if (!postgres_) throw std::runtime_error("the farm's PostgreSQL server: " + why);
    database_ = postgres_->createDatabase();
    if (database_.empty()) throw std::runtime_error("the farm's PostgreSQL server: cannot create a database");
    for (int k = 0; k < coordinators; ++k)
      databaseFrom_.push_back(
          test::PostgresServer::tcpUri(net_.databaseAddressFrom(k), test::PostgresServer::databaseOf(database_)));
#else
    throw std::runtime_error("a farm of several coordinators needs PostgreSQL (built without RIBFARM_POSTGRESQL)");
#endif
  }
  client_ = newClient(std::chrono::seconds(3));
}

std::string NetnsFarm::coordinatorEndpoint(int k) const {
  return "tcp://" + net_.coordinatorAddress(k) + ":" + std::to_string(kCoordinatorPort);
}

std::string NetnsFarm::endpointFromSpoke(int i) const {
  if (coordinatorCount() == 1) return "tcp://" + net_.hubAddressFromSpoke(i) + ":" + std::to_string(kCoordinatorPort);
  return endpointFromTest();
}

std::string NetnsFarm::endpointFromTest() const {
  if (coordinatorCount() == 1) return "tcp://" + net_.hubAddressFromTest() + ":" + std::to_string(kCoordinatorPort);
  std::string all;
  for (int k = 0; k < coordinatorCount(); ++k) all += (k ? "," : "") + coordinatorEndpoint(k);
  return all;
}

std::unique_ptr<farmclient::FarmClient> NetnsFarm::newClient(std::chrono::milliseconds timeout) const {
  auto client = std::make_unique<farmclient::FarmClient>(endpointFromTest(), timeout);
  client->useCurve(keys_.client());
  return client;
}

NetnsFarm::~NetnsFarm() {
  for (pid_t& pid : workers_) reap(pid);
  for (pid_t& pid : coordinators_) reap(pid);
  for (auto m = mounts_.rbegin(); m != mounts_.rend(); ++m) umount2(m->c_str(), MNT_DETACH);
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

pid_t NetnsFarm::spawn(const std::string& netns, const std::vector<std::string>& args, const std::string& log) {
  // Everything the child needs is prepared before fork: after it, only system calls.
  const std::string nsPath = "/var/run/netns/" + netns;
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(125);  // the test died before the line above
    int ns = open(nsPath.c_str(), O_RDONLY | O_CLOEXEC);
    if (ns < 0 || setns(ns, CLONE_NEWNET) != 0) _exit(126);
    int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, STDERR_FILENO);
      dup2(fd, STDOUT_FILENO);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

void NetnsFarm::reap(pid_t& pid) {
  if (pid <= 0) return;
  kill(pid, SIGKILL);
  kill(pid, SIGCONT);
  waitpid(pid, nullptr, 0);
  pid = 0;
}

void NetnsFarm::startCoordinator(int k) {
  pid_t& pid = coordinators_.at(size_t(k));
  if (pid > 0) throw std::runtime_error("coordinator " + std::to_string(k) + " is running");
  const std::string listen = "tcp://0.0.0.0:" + std::to_string(kCoordinatorPort);
  if (coordinatorCount() == 1) {
    pid = spawn(net_.hub(), coordinatorCommand(listen, stateDir(), keys_), dir_ + "/coordinator.log");
    return;
  }
  pid = spawn(net_.coordinatorHost(k),
              coordinatorCommand(listen, stateDir(), keys_, databaseFrom_.at(size_t(k)), coordinatorEndpoint(k)),
              dir_ + "/coordinator-" + std::to_string(k) + ".log");
}

bool NetnsFarm::startCoordinators(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  const auto left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
  };
  for (int k = 0; k < coordinatorCount(); ++k) {
    startCoordinator(k);
    if (coordinatorCount() == 1) return true;
    const bool up = test::FarmHarness::waitFor(
        [&] { return k == 0 ? leads(0) : coordinatorLog(k).find("as a standby") != std::string::npos; }, left());
    if (!up) return false;
  }
  return true;
}

void NetnsFarm::killCoordinator(int k) { reap(coordinators_.at(size_t(k))); }

void NetnsFarm::stopCoordinator(int k, std::chrono::milliseconds grace) { terminate(coordinators_.at(size_t(k)), grace); }

bool NetnsFarm::leads(int k) {
  zmq::context_t context;
  ribfarm::v1::Envelope status;
  status.mutable_status();
  auto answer = proto::callCoordinator(context, coordinatorEndpoint(k), std::move(status), std::chrono::seconds(1),
                                       &keys_.client());
  return answer && answer->has_jobs();
}

int NetnsFarm::leader() {
  for (int k = 0; k < coordinatorCount(); ++k)
    if (coordinatorRunning(k) && leads(k)) return k;
  return -1;
}

void NetnsFarm::startWorker(int i, int threads, int slots) {
  if (workers_.at(size_t(i)) > 0) throw std::runtime_error("worker " + std::to_string(i) + " is running");
  workers_[size_t(i)] = spawn(net_.spoke(i), workerCommand(endpointFromSpoke(i), cacheDir(i), threads, slots, keys_),
                              dir_ + "/worker-" + std::to_string(i) + ".log");
}

void NetnsFarm::killWorker(int i) { reap(workers_.at(size_t(i))); }

void NetnsFarm::stopWorker(int i, std::chrono::milliseconds grace) { terminate(workers_.at(size_t(i)), grace); }

void NetnsFarm::terminate(pid_t& pid, std::chrono::milliseconds grace) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) {
      pid = 0;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  reap(pid);
}

void NetnsFarm::signalWorker(int i, int signal) {
  if (workers_.at(size_t(i)) > 0) kill(workers_[size_t(i)], signal);
}

pid_t NetnsFarm::workerPid(int i) const { return workers_.at(size_t(i)); }

void NetnsFarm::mountTmpfs(const std::string& path, size_t bytes) {
  fs::create_directories(path);
  const std::string options = "size=" + std::to_string(bytes);
  if (mount("tmpfs", path.c_str(), "tmpfs", 0, options.c_str()) != 0)
    throw std::runtime_error("cannot mount a tmpfs at " + path);
  mounts_.push_back(path);
}

std::string NetnsFarm::coordinatorLog(int k) const {
  const std::string name = coordinatorCount() == 1 ? "coordinator" : "coordinator-" + std::to_string(k);
  return farm::readWholeFile(dir_ + "/" + name + ".log").value_or("");
}

std::string NetnsFarm::coordinatorLog() const {
  std::string all;
  for (int k = 0; k < coordinatorCount(); ++k) all += coordinatorLog(k);
  return all;
}

std::string NetnsFarm::logs() const {
  std::string all;
  for (int k = 0; k < coordinatorCount(); ++k) all += "--- coordinator " + std::to_string(k) + "\n" + coordinatorLog(k);
  for (int i = 0; i < workerCount(); ++i)
    all += "--- worker " + std::to_string(i) + "\n" +
           farm::readWholeFile(dir_ + "/worker-" + std::to_string(i) + ".log").value_or("");
  return all;
}

uint64_t NetnsFarm::submit(const std::string& name, const std::string& rib, const std::string& outDir,
                           const std::string& buckets) {
  ribfarm::v1::JobSubmit job;
  job.set_name(name);
  job.set_source_name(name);
  job.set_rib(rib);
  job.set_out_dir(outDir);
  job.set_buckets(buckets);
  auto reply = client_->submit(job);
  return reply && reply->error().empty() ? reply->job_id() : 0;
}

bool NetnsFarm::waitWorkers(int n, std::chrono::milliseconds timeout) {
  return test::FarmHarness::waitFor(
      [&] {
        auto list = client_->workers();
        return list && list->workers_size() == n;
      },
      timeout);
}

std::optional<ribfarm::v1::JobStatus> NetnsFarm::job(uint64_t id) {
  auto list = client_->jobs(id);
  if (!list || list->jobs_size() == 0) return std::nullopt;
  return list->jobs(0);
}

std::optional<ribfarm::v1::JobStatus> NetnsFarm::waitJob(uint64_t id, std::chrono::milliseconds timeout) {
  std::optional<ribfarm::v1::JobStatus> last;
  bool ended = test::FarmHarness::waitFor(
      [&] {
        if (auto s = job(id)) last = s;
        return last && (last->state() == "done" || last->state() == "failed" || last->state() == "cancelled");
      },
      timeout);
  if (!ended) return std::nullopt;
  return last;
}

std::map<uint64_t, int> NetnsFarm::taskHolders() {
  std::map<uint64_t, int> out;
  auto list = client_->workers();
  if (!list) return out;
  for (const auto& w : list->workers()) {
    auto colon = w.host().rfind(':');
    int index = -1;
    if (colon != std::string::npos)
      for (int i = 0; i < workerCount(); ++i)
        if (std::to_string(workers_[size_t(i)]) == w.host().substr(colon + 1)) index = i;
    for (uint64_t t : w.task_ids()) out[t] = index;
  }
  return out;
}

std::set<uint64_t> NetnsFarm::tasksHeldBy(int i) {
  std::set<uint64_t> out;
  for (auto [task, holder] : taskHolders())
    if (holder == i) out.insert(task);
  return out;
}

}  // namespace ribfarm::faults
