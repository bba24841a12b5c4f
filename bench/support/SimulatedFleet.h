#pragma once
// A simulated fleet for bench_fleet_sim: N DEALER sockets, each a worker of one slot that
// speaks the real protocol (hello, a heartbeat a second, a no-op result for every offer,
// hello again on Reconnect), served by a few threads that each own a share of the sockets
// behind one epoll set, so a fleet of thousands answers at once and keeps its heartbeats on
// time. Each worker's heartbeat has its own phase within the second (real workers are not in
// step); a heartbeat sent more than `lateSeconds` after it was due is counted as late, so a
// stall can be told apart: a late fleet, or a coordinator that lost workers on time.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>
#include <zmq.hpp>

namespace ribfarm::bench {

struct FleetCounts {
  uint64_t sent = 0, received = 0, results = 0;
  uint64_t beats = 0, lateBeats = 0;  // heartbeats sent, and those sent late
  double latestBeatSeconds = 0;  // the most a heartbeat was sent after it was due
  uint64_t reconnects = 0;  // Reconnect messages: workers the coordinator had given up on
  uint64_t joined = 0;  // workers the coordinator has written to: their hello was taken
};

class SimulatedFleet {
 public:
  // Starts serving at once: the workers say hello from their threads.
  SimulatedFleet(zmq::context_t& context, const std::string& endpoint, int workers, int threads,
                 double lateSeconds = 0.5);
  ~SimulatedFleet();
  SimulatedFleet(const SimulatedFleet&) = delete;
  SimulatedFleet& operator=(const SimulatedFleet&) = delete;

  FleetCounts counts() const;

 private:
  class Shard;
  std::atomic<bool> stop_{false};
  std::vector<std::unique_ptr<Shard>> shards_;
  std::vector<std::thread> threads_;
};

}  // namespace ribfarm::bench
