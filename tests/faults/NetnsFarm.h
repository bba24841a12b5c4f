#pragma once
// A farm spread over network namespaces (NetnsTopology): the coordinator in the hub, worker
// i in spoke i, each reaching the coordinator over its own veth link over TCP, and a client
// in the test's namespace. Every process it starts dies with the test (PR_SET_PDEATHSIG: with
// the thread that started it, so start them from one that lives as long as they should), and
// the destructor kills and reaps them, unmounts what it mounted and removes the namespaces
// and the scratch directory, so a failing or timed-out case leaves nothing.
//
// A farm of several coordinators: each in a coordinator host of its own, on one PostgreSQL
// database in the database host (a server of the farm's own, on TCP there); workers and
// clients are given every coordinator ("A,B") and follow the leader.
#include <sys/types.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "client/farmclient/FarmClient.h"
#include "tests/faults/FarmCommands.h"
#include "tests/faults/NetnsTopology.h"

namespace ribfarm::test {
class PostgresServer;
}

namespace ribfarm::faults {

constexpr int kCoordinatorPort = 7370;

class NetnsFarm {
 public:
  // Throws std::runtime_error when the namespaces, keys or (for coordinators > 1) the
  // database server cannot be made.
  explicit NetnsFarm(int workers, int coordinators = 1);
  ~NetnsFarm();
  NetnsFarm(const NetnsFarm&) = delete;
  NetnsFarm& operator=(const NetnsFarm&) = delete;

  NetnsTopology& net() { return net_; }
  farmclient::FarmClient& client() { return *client_; }
  // Another client of the farm (with its CURVE keys), for a thread of its own.
  std::unique_ptr<farmclient::FarmClient> newClient(std::chrono::milliseconds timeout) const;
  const std::string& dir() const { return dir_; }
  const std::string& stateDir() const { return stateDir_; }
  // What the ledger reads the coordinators' state from: the state directory (SQLite), or the
  // database's URI on the server's Unix socket.
  std::string stateSource() const { return database_.empty() ? stateDir_ : database_; }
  // The database server of a farm of several coordinators (to kill and restart); else null.
  test::PostgresServer* databaseServer() const { return postgres_.get(); }
  // Where the coordinator keeps its state from its next start (default: DIR/state).
  void useStateDir(std::string path) { stateDir_ = std::move(path); }
  std::string cacheDir(int worker) const { return dir_ + "/worker-" + std::to_string(worker); }
  int workerCount() const { return net_.spokeCount(); }

  int coordinatorCount() const { return int(coordinators_.size()); }
  // Starts every coordinator: the first, and then each other once the one before leads or
  // stands by, so the first leads (workers started before a leader answers may find it silent
  // and stay with a standby that names it: see docs/faults.md). False, with the logs' story
  // left to the caller, when that took longer than `timeout`.
  bool startCoordinators(std::chrono::milliseconds timeout);
  void startCoordinator(int k = 0);
  void killCoordinator(int k = 0);  // SIGKILL, reaped
  // SIGTERM, reaped; SIGKILL if it has not exited within `grace`.
  void stopCoordinator(int k, std::chrono::milliseconds grace);
  pid_t coordinatorPid(int k = 0) const { return coordinators_.at(size_t(k)); }
  bool coordinatorRunning(int k) const { return coordinatorPid(k) > 0; }
  // True when coordinator k, asked alone, answers as the leader (a job list, not NotLeader).
  bool leads(int k);
  // The coordinator leading now; -1 when none answers as the leader.
  int leader();
  void startWorker(int i, int threads = 1, int slots = 1);
  void killWorker(int i);  // SIGKILL, reaped
  // SIGTERM, reaped; SIGKILL if it has not exited within `grace`.
  void stopWorker(int i, std::chrono::milliseconds grace);
  void signalWorker(int i, int signal);
  pid_t workerPid(int i) const;
  bool workerRunning(int i) const { return workerPid(i) > 0; }

  // A tmpfs of `bytes` at `path` (created), unmounted by the destructor.
  void mountTmpfs(const std::string& path, size_t bytes);
  std::string coordinatorLog(int k) const;
  std::string coordinatorLog() const;  // every coordinator's, one after the other
  // The coordinator's log and every worker's, headed by their names (for failure messages).
  std::string logs() const;

  // Submits RIB text as a job writing its frames to `outDir`; 0 when refused or unanswered.
  uint64_t submit(const std::string& name, const std::string& rib, const std::string& outDir,
                  const std::string& buckets);
  bool waitWorkers(int n, std::chrono::milliseconds timeout);
  std::optional<ribfarm::v1::JobStatus> job(uint64_t id);
  std::optional<ribfarm::v1::JobStatus> waitJob(uint64_t id, std::chrono::milliseconds timeout);
  // The tasks worker i holds now, as the coordinator lists them (by the pid in its name).
  std::set<uint64_t> tasksHeldBy(int i);
  // Every task some worker holds now, and which worker index holds it (-1: not ours).
  std::map<uint64_t, int> taskHolders();

 private:
  pid_t spawn(const std::string& netns, const std::vector<std::string>& args, const std::string& log);
  void reap(pid_t& pid);
  void terminate(pid_t& pid, std::chrono::milliseconds grace);
  // What workers in spoke i and clients are given: the hub, or every coordinator host.
  std::string endpointFromSpoke(int i) const;
  std::string endpointFromTest() const;
  std::string coordinatorEndpoint(int k) const;  // coordinator host k's, from anywhere

  NetnsTopology net_;
  std::unique_ptr<test::PostgresServer> postgres_;  // after net_: stopped before its host goes
  std::string dir_, stateDir_, database_;
  std::vector<std::string> databaseFrom_;  // the database's URI from coordinator host k (TCP)
  FarmKeys keys_;
  std::unique_ptr<farmclient::FarmClient> client_;
  std::vector<pid_t> coordinators_;
  std::vector<pid_t> workers_;
  std::vector<std::string> mounts_;
};

}  // namespace ribfarm::faults
