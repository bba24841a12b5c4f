#pragma once
// The worker daemon's connection to its coordinator: a ZeroMQ DEALER that says hello with
// the host's capacity, sends a heartbeat every second, takes task leases up to its slots,
// fetches the blobs a task needs that its cache lacks (verifying each hash), renders tasks
// one after another on a render thread with every core, and returns the results. A render
// stops when the coordinator revokes its lease, when it passes the task's time or memory
// limit (watched every 100 ms) and when the worker stops; the result says why. A
// coordinator silent for three heartbeats is given up on; the worker connects again with a
// growing pause and says hello again. Why a connection fails (nothing listening, its key
// refused, CURVE required) is logged as soon as the connection shows it, once until it
// changes. Given several coordinators (one leads, the others stand by), it follows the
// leader: a standby's NotLeader sends it to the leader named, a silent one to the next.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>
#include <zmq.hpp>

#include "farm/BlobStore.h"
#include "proto/CurveKeys.h"
#include "proto/Wire.h"
#include "proto/ribfarm.pb.h"
#include "worker/TaskMemory.h"
#include "worker/TaskRenderer.h"

namespace ribfarm::worker {

struct WorkerSettings {
  std::string coordinator = "tcp://127.0.0.1:7370";  // or several, "A,B"
  std::string cacheDir = "ribfarm-worker-cache";
  uint64_t cacheBytes = uint64_t(2) << 30;
  int threads = 0;  // render threads; 0: every core
  int slots = 2;    // tasks taken at once: one rendering, the next fetching its blobs
  std::string host;  // reported name; empty: the host name and process id
  bool verbose = true;
  std::optional<proto::CurveClientKeys> curve;  // CURVE to the coordinator; none: plain
};

class Worker {
 public:
  explicit Worker(WorkerSettings settings);
  ~Worker();

  // Serves until `stop` becomes true.
  void run(const std::atomic<bool>& stop);

 private:
  using Clock = std::chrono::steady_clock;
  struct Pending {
    ribfarm::v1::TaskOffer offer;
    std::set<std::string> missing;  // blob hashes asked for
  };

  void connect();
  // The next coordinator to try after `target_`: the leader a standby named, or the next given.
  void moveOn(const std::string& leader = {});
  void handle(const ribfarm::v1::Envelope& e);
  void offer(const ribfarm::v1::TaskOffer& o);
  void blob(const ribfarm::v1::BlobReply& b);
  void revoked(const ribfarm::v1::LeaseRevoked& r);
  // Stops the render in hand once it passes its task's limits.
  void watchRender();
  void startReady();
  void fail(const ribfarm::v1::TaskOffer& o, const std::string& error);
  void send(ribfarm::v1::Envelope e);
  void renderLoop();
  void log(const std::string& line) const;

  WorkerSettings settings_;
  std::vector<std::string> endpoints_;  // settings_.coordinator's
  std::string target_;  // the coordinator connected to
  std::string silent_;  // the coordinator last left for its silence, until another answers
  Clock::time_point silentSince_;  // when it was left
  farm::BlobStore cache_;
  std::string scratch_;
  zmq::context_t context_;
  std::unique_ptr<zmq::socket_t> socket_;
  std::unique_ptr<proto::ConnectionWatch> watch_;  // socket_'s connections
  std::string problem_;  // why the coordinator cannot be reached, as last logged; empty: none known
  zmq::socket_t wakeSend_, wakeReceive_;  // the render thread's "a result is ready"
  Clock::time_point lastHeard_, lastSent_;
  std::chrono::milliseconds backoff_{250};

  std::map<uint64_t, Pending> pending_;  // by lease id, waiting for blobs
  std::set<uint64_t> revokedLeases_;     // whose results the coordinator will reject

  // Shared with the render thread.
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::pair<ribfarm::v1::TaskOffer, std::string>> queue_;  // offer, sandbox
  std::deque<ribfarm::v1::TaskResult> results_;
  bool quit_ = false;
  struct Rendering {  // the task on the render thread
    const ribfarm::v1::TaskOffer* offer;
    Clock::time_point started;
    const TaskMemory* memory;
    TaskStop* stop;
  };
  std::optional<Rendering> rendering_;
  Clock::time_point lastWatched_;
  std::thread renderThread_;
  std::optional<ribfarm::v1::TaskCrash> crashed_;  // an earlier process's note: told in the first hello
};

}  // namespace ribfarm::worker
