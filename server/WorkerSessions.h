#pragma once
// The workers connected to the coordinator, without sockets or clocks: who said hello (as
// what, with how many slots), when each was last heard from, and what its results added up
// to. Heartbeats go out every interval; a worker silent for `liveness` intervals is lost.
// Time comes in as seconds from the caller's clock.
#include <cstdint>
#include <deque>
#include <list>
#include <map>
#include <string>
#include <vector>

#include "proto/ribfarm.pb.h"
#include "server/Scheduler.h"

namespace ribfarm::server {

struct WorkerSession {
  std::string id;  // shown for it in logs and lists: random, never its routing id
  ribfarm::v1::WorkerHello hello;  // as it said it, bounded and escaped
  double lastSeen = 0;
  uint64_t done = 0, failed = 0;
  double taskSeconds = 0, waitSeconds = 0;  // what its results report, summed
  std::deque<std::string> recentErrors;  // its latest failed attempts' errors, oldest first
  std::list<WorkerId>::iterator bySilence;  // its place in WorkerSessions' order of lastSeen
};

class WorkerSessions {
 public:
  // The most slots a worker may ask for (tasks it holds at once): renderers use two, the
  // dispatch benchmark's no-op workers 256; without a bound a peer could hoard every task.
  static constexpr uint32_t kMaxSlots = 1024;
  // The failed attempts' errors a session keeps for the worker list (the web monitor).
  static constexpr size_t kRecentErrors = 5;

  // The first heartbeat is due an interval after `now`.
  WorkerSessions(double heartbeatSeconds, int liveness, double now);
  WorkerSessions(const WorkerSessions&) = delete;  // the silence order points into its own sessions
  WorkerSessions& operator=(const WorkerSessions&) = delete;
  WorkerSessions(WorkerSessions&&) = default;
  WorkerSessions& operator=(WorkerSessions&&) = default;

  // A new session for `peer` under `id`; what it says of itself is logged, listed and quoted
  // in job errors, so its texts are bounded and escaped and its slots clamped. A session
  // the peer had before must have left first.
  const WorkerSession& join(const WorkerId& peer, const ribfarm::v1::WorkerHello& hello, std::string id, double now);
  void leave(const WorkerId& peer);
  bool has(const WorkerId& peer) const { return sessions_.count(peer) != 0; }
  size_t size() const { return sessions_.size(); }
  const std::map<WorkerId, WorkerSession>& all() const { return sessions_; }

  // Any message of a known peer keeps it alive.
  void heard(const WorkerId& peer, double now);
  // A result of `peer`'s: its time was spent whether or not the result counts.
  void spent(const WorkerId& peer, double taskSeconds, double waitSeconds);
  // An attempt of `peer`'s was accepted (done) or failed, for `error`.
  void attemptEnded(const WorkerId& peer, bool done, const std::string& error = {});

  // True once an interval: the turn that sends the heartbeats and looks for silent workers.
  bool heartbeatDue(double now);
  // The workers silent past the heartbeat expiry, by routing id; it costs what it finds, not
  // the fleet.
  std::vector<WorkerId> silent(double now) const;
  double expirySeconds() const { return heartbeatSeconds_ * liveness_; }
  int liveness() const { return liveness_; }

  // "worker HOST (ID)", or "an unknown worker".
  std::string name(const WorkerId& peer) const;
  // `ribfarm workers`: each session with the tasks `scheduler` has leased it.
  ribfarm::v1::WorkerList list(const Scheduler& scheduler, double now) const;

 private:
  double heartbeatSeconds_;
  int liveness_;
  double lastHeartbeat_;
  // Every session once, longest silent first: hearing from a worker moves it to the end.
  void placeBySilence(WorkerSession& w);

  std::map<WorkerId, WorkerSession> sessions_;
  std::list<WorkerId> bySilence_;
};

}  // namespace ribfarm::server
