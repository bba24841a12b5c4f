#include "bench/support/SimulatedFleet.h"

#include <sys/epoll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "proto/Wire.h"

namespace ribfarm::bench {
namespace v1 = ribfarm::v1;
using Clock = std::chrono::steady_clock;

// A share of the fleet: its sockets, polled through their ZMQ_FDs in one epoll set, and a
// timer wheel of one slot per worker (worker j of m beats at phase j/m of each second).
class SimulatedFleet::Shard {
 public:
  Shard(zmq::context_t& context, std::string endpoint, int first, int count, double lateSeconds,
        const std::atomic<bool>& stop)
      : context_(context), endpoint_(std::move(endpoint)), first_(first), count_(count), lateSeconds_(lateSeconds),
        stop_(stop) {}

  void run() {
    heard_.assign(size_t(count_), false);
    epoll_ = epoll_create1(EPOLL_CLOEXEC);
    if (epoll_ < 0) throw std::runtime_error("epoll_create1 failed");
    for (int j = 0; j < count_; ++j) {
      sockets_.emplace_back(context_, zmq::socket_type::dealer);
      zmq::socket_t& s = sockets_.back();
      s.set(zmq::sockopt::linger, 0);
      s.connect(endpoint_);
      epoll_event ev{};
      ev.events = EPOLLIN;
      ev.data.u32 = uint32_t(j);
      epoll_ctl(epoll_, EPOLL_CTL_ADD, s.get(zmq::sockopt::fd), &ev);
      hello(j);
    }
    start_ = Clock::now();
    std::vector<epoll_event> ready(256);
    while (!stop_.load(std::memory_order_relaxed)) {
      // The beats now due, a round at most, so answering offers never waits long for them.
      Clock::time_point now;
      for (int n = 0; n < count_ && dueAt() <= (now = Clock::now()); ++n) {
        beat(next_, std::chrono::duration<double>(now - dueAt()).count());
        if (++next_ == count_) {
          next_ = 0;
          ++round_;
        }
      }
      const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(dueAt() - Clock::now());
      const int n = epoll_wait(epoll_, ready.data(), int(ready.size()), int(std::clamp<int64_t>(wait.count(), 0, 50)));
      for (int i = 0; i < n; ++i) drain(int(ready[size_t(i)].data.u32));
    }
    sockets_.clear();
    close(epoll_);
  }

  std::atomic<uint64_t> sent{0}, received{0}, results{0}, beats{0}, lateBeats{0}, reconnects{0}, joined{0};
  std::atomic<int64_t> latestBeatMicros{0};

 private:
  // When the next worker's heartbeat of this round is due.
  Clock::time_point dueAt() const {
    return start_ + std::chrono::duration_cast<Clock::duration>(proto::kHeartbeatInterval *
                                                                (double(round_) + double(next_) / count_));
  }

  void send(int j, v1::Envelope e) {
    if (proto::sendEnvelope(sockets_[size_t(j)], std::move(e))) sent.fetch_add(1, std::memory_order_relaxed);
  }

  v1::Envelope helloOf(int j) const {
    v1::Envelope e;
    v1::WorkerHello* h = e.mutable_hello();
    h->set_host("fleet-" + std::to_string(first_ + j));
    h->set_cores(1);
    h->set_memory_bytes(uint64_t(1) << 30);
    h->set_version("0.1.0");
    h->set_slots(1);
    return e;
  }

  void hello(int j) {
    send(j, helloOf(j));
    drain(j);
  }

  void beat(int j, double late) {
    v1::Envelope e;
    e.mutable_heartbeat();
    send(j, std::move(e));
    beats.fetch_add(1, std::memory_order_relaxed);
    if (late > lateSeconds_) lateBeats.fetch_add(1, std::memory_order_relaxed);
    const int64_t micros = int64_t(late * 1e6);
    if (micros > latestBeatMicros.load(std::memory_order_relaxed)) latestBeatMicros.store(micros, std::memory_order_relaxed);
    drain(j);
  }

  // A socket's ZMQ_FD only says something changed: every use of the socket ends by reading
  // until ZMQ_EVENTS shows no message waiting, or a wake-up could be lost.
  void drain(int j) {
    zmq::socket_t& s = sockets_[size_t(j)];
    while (s.get(zmq::sockopt::events) & ZMQ_POLLIN) {
      while (auto in = proto::receiveEnvelope(s, false)) {
        received.fetch_add(1, std::memory_order_relaxed);
        if (!heard_[size_t(j)]) {
          heard_[size_t(j)] = true;
          joined.fetch_add(1, std::memory_order_relaxed);
        }
        const v1::Envelope& e = in->envelope;
        if (e.has_offer()) {
          v1::Envelope out;
          v1::TaskResult* r = out.mutable_result();
          r->set_task_id(e.offer().task_id());
          r->set_lease_id(e.offer().lease_id());
          r->set_fencing_token(e.offer().fencing_token());
          r->set_lease_token(e.offer().lease_token());
          r->set_ok(true);
          send(j, std::move(out));
          results.fetch_add(1, std::memory_order_relaxed);
        } else if (e.has_reconnect()) {
          reconnects.fetch_add(1, std::memory_order_relaxed);
          send(j, helloOf(j));
        }
      }
    }
  }

  zmq::context_t& context_;
  const std::string endpoint_;
  const int first_, count_;
  const double lateSeconds_;
  const std::atomic<bool>& stop_;
  int epoll_ = -1;
  std::vector<zmq::socket_t> sockets_;
  std::vector<bool> heard_;  // per worker: has the coordinator written to it
  Clock::time_point start_;
  int next_ = 0;  // the next worker to beat, in round_
  uint64_t round_ = 0;
};

SimulatedFleet::SimulatedFleet(zmq::context_t& context, const std::string& endpoint, int workers, int threads,
                               double lateSeconds) {
  threads = std::clamp(threads, 1, std::max(1, workers));
  for (int t = 0, first = 0; t < threads; ++t) {
    const int count = workers / threads + (t < workers % threads);
    shards_.push_back(std::make_unique<Shard>(context, endpoint, first, count, lateSeconds, stop_));
    first += count;
  }
  for (auto& shard : shards_)
    threads_.emplace_back([s = shard.get()] {
      try {
        s->run();
      } catch (const std::exception& e) {  // a socket or epoll the system refused: the bench cannot go on
        std::fprintf(stderr, "bench_fleet_sim: a fleet thread stopped: %s\n", e.what());
        std::_Exit(1);
      }
    });
}

SimulatedFleet::~SimulatedFleet() {
  stop_ = true;
  for (std::thread& t : threads_) t.join();
}

FleetCounts SimulatedFleet::counts() const {
  FleetCounts c;
  for (const auto& s : shards_) {
    c.sent += s->sent;
    c.received += s->received;
    c.results += s->results;
    c.beats += s->beats;
    c.lateBeats += s->lateBeats;
    c.reconnects += s->reconnects;
    c.joined += s->joined;
    c.latestBeatSeconds = std::max(c.latestBeatSeconds, double(s->latestBeatMicros) / 1e6);
  }
  return c;
}

}  // namespace ribfarm::bench
