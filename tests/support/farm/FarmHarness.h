#pragma once
// Real farm processes for the integration tests: a coordinator and workers started from
// their binaries on an ipc endpoint in a per-test scratch directory (so tests running in
// parallel share nothing), a client to talk to them, ribrender for reference frames, and
// pixel comparison of written frames.
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "client/farmclient/FarmClient.h"

namespace ribfarm::test {

class FarmHarness {
 public:
  // `endpoint`: what the coordinator listens on and workers connect to, as their command
  // lines take it (default: ipc in the scratch directory).
  explicit FarmHarness(std::string endpoint = {});
  ~FarmHarness();  // kills (and reaps) every process it started, removes the scratch directory

  const std::string& dir() const { return dir_; }
  const std::string& endpoint() const { return endpoint_; }
  farmclient::FarmClient& client() { return client_; }

  // The coordinators it starts keep their state in the database at `uri` (postgresql://...),
  // their files in the scratch directory's state/ as before.
  void useStateDatabase(std::string uri) { stateDatabase_ = std::move(uri); }
  // What workers and the client are given from now on: several coordinators' "A,B".
  void useEndpoints(std::string endpoints);
  pid_t startCoordinator(const std::vector<std::string>& extra = {});
  // A coordinator listening on `listen`, logging to `log`.log in the scratch directory; back
  // once it says it listens (leading or standing by).
  pid_t startCoordinatorAt(const std::string& listen, const std::string& log, const std::vector<std::string>& extra = {});
  pid_t startWorker(int threads = 1, const std::vector<std::string>& extra = {});
  // A worker given `coordinator` rather than the harness's endpoint; its log is worker-N.log.
  pid_t startWorkerAt(const std::string& coordinator, int threads = 1, const std::vector<std::string>& extra = {});
  // SIGKILL, and back once the process is gone (its sockets closed, its address free).
  static void killNow(pid_t pid);
  // Every line the coordinators have logged so far (to `log`.log).
  std::string coordinatorLog(const std::string& log = "coordinator") const;
  // The raw RIB port a coordinator started with --rib-port logged; empty if it did not in time.
  std::string ribPort() const;
  // The port of the coordinator's log line that starts "PREFIX<port>" (30 s at most); 0 if none.
  int loggedPort(const std::string& prefix) const;

  // Writes `text` as a file in the scratch directory and returns its path.
  std::string writeFile(const std::string& name, const std::string& text) const;
  // Submits a RIB file (with the files it refers to) writing frames to `outDir`.
  uint64_t submit(const std::string& rib, const std::string& outDir, const std::string& buckets = "auto");
  // Polls until `done` is true or `timeout` passes.
  static bool waitFor(const std::function<bool()>& done, std::chrono::milliseconds timeout);
  // Polls the job until it ends; nullopt on timeout.
  std::optional<ribfarm::v1::JobStatus> waitJob(uint64_t job, std::chrono::milliseconds timeout);
  // The job's status now (answered once the coordinator has committed what it says).
  std::optional<ribfarm::v1::JobStatus> jobStatus(uint64_t job);
  // Waits until the coordinator knows `n` workers.
  bool waitWorkers(int n, std::chrono::milliseconds timeout);
  // The workers the coordinator knows, and the tasks each holds, by pid (from the names).
  std::map<pid_t, int> runningTasksByWorker();

 private:
  pid_t spawn(const std::vector<std::string>& args, const std::string& log);

  std::string dir_, endpoint_, stateDatabase_;
  farmclient::FarmClient client_;
  std::vector<pid_t> started_;
  int workers_ = 0;
};

// A raw RIB connection to a coordinator's --rib-port on loopback, as a modeler's.
class RibConnection {
 public:
  explicit RibConnection(const std::string& port);
  ~RibConnection();
  RibConnection(const RibConnection&) = delete;
  RibConnection& operator=(const RibConnection&) = delete;
  bool connected() const { return fd_ >= 0; }
  bool send(std::string_view bytes);
  void end();           // the stream ends: the coordinator answers once it has stored the job
  std::string answer();  // the coordinator's answer, read to the connection's close (60 s at most)

 private:
  int fd_ = -1;
};

// Runs a program to its end; its exit status, with its standard output and error in `output`.
int runProgram(const std::vector<std::string>& args, std::string& output);

// Runs ribrender on `rib`, from the RIB's directory, with its frames written to `outDir`
// (absolute); true when it exits 0.
bool renderWithRibrender(const std::string& rib, const std::string& outDir);
// Empty when the two image files hold the same pixels (read as float); else why not.
std::string samePixels(const std::string& a, const std::string& b);

// A scene of `frames` frames "frame.NNNN.tif" of width x height pixels with `samples`^2
// pixel samples: spheres and a ground polygon under two lights, different in every frame.
std::string animationRib(int frames, int width, int height, int samples);

// A job's state, error and frames (each frame's state, what it waits for, its errors), for
// failure messages.
std::string framesText(const ribfarm::v1::JobStatus& job);
// The metrics port a coordinator started with --metrics-port 0 logged; 0 if it did not in time.
int metricsPort(const FarmHarness& farm);
// A gauge's or counter's value in a Prometheus text page; -1 when it is not there.
long metric(const std::string& page, const std::string& name);

// Starts `args` (argv[0] a path) with its output appended to `log`; the caller reaps it.
pid_t startProcess(const std::vector<std::string>& args, const std::string& log);

}  // namespace ribfarm::test
