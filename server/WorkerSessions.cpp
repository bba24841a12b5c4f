#include "server/WorkerSessions.h"

#include <algorithm>

#include "proto/Wire.h"

namespace ribfarm::server {
namespace v1 = ribfarm::v1;

WorkerSessions::WorkerSessions(double heartbeatSeconds, int liveness, double now)
    : heartbeatSeconds_(heartbeatSeconds), liveness_(liveness), lastHeartbeat_(now) {}

const WorkerSession& WorkerSessions::join(const WorkerId& peer, const v1::WorkerHello& hello, std::string id,
                                          double now) {
  const bool known = sessions_.count(peer) != 0;
  WorkerSession& w = sessions_[peer];
  const auto place = known ? w.bySilence : bySilence_.insert(bySilence_.end(), peer);
  w = WorkerSession{};
  w.bySilence = place;
  w.id = std::move(id);
  w.hello = hello;
  w.hello.set_host(proto::peerText(hello.host()));
  w.hello.set_version(proto::peerText(hello.version(), 64));
  w.hello.set_slots(std::clamp(hello.slots(), 1u, kMaxSlots));
  w.lastSeen = now;
  placeBySilence(w);
  return w;
}

void WorkerSessions::leave(const WorkerId& peer) {
  auto w = sessions_.find(peer);
  if (w == sessions_.end()) return;
  bySilence_.erase(w->second.bySilence);
  sessions_.erase(w);
}

void WorkerSessions::heard(const WorkerId& peer, double now) {
  auto w = sessions_.find(peer);
  if (w == sessions_.end()) return;
  w->second.lastSeen = now;
  placeBySilence(w->second);
}

void WorkerSessions::placeBySilence(WorkerSession& w) {
  // Times come in order, so this is the end; an earlier time walks back to its place.
  auto after = bySilence_.end();
  while (after != bySilence_.begin()) {
    auto before = std::prev(after);
    if (before != w.bySilence && sessions_.at(*before).lastSeen <= w.lastSeen) break;
    after = before;
  }
  if (after != w.bySilence) bySilence_.splice(after, bySilence_, w.bySilence);
}

void WorkerSessions::spent(const WorkerId& peer, double taskSeconds, double waitSeconds) {
  if (auto w = sessions_.find(peer); w != sessions_.end()) {
    w->second.taskSeconds += taskSeconds;
    w->second.waitSeconds += waitSeconds;
  }
}

void WorkerSessions::attemptEnded(const WorkerId& peer, bool done, const std::string& error) {
  auto w = sessions_.find(peer);
  if (w == sessions_.end()) return;
  ++(done ? w->second.done : w->second.failed);
  if (done) return;
  w->second.recentErrors.push_back(error);
  if (w->second.recentErrors.size() > kRecentErrors) w->second.recentErrors.pop_front();
}

bool WorkerSessions::heartbeatDue(double now) {
  if (now - lastHeartbeat_ < heartbeatSeconds_) return false;
  lastHeartbeat_ = now;
  return true;
}

std::vector<WorkerId> WorkerSessions::silent(double now) const {
  std::vector<WorkerId> peers;
  for (const WorkerId& peer : bySilence_) {
    if (now - sessions_.at(peer).lastSeen <= expirySeconds()) break;
    peers.push_back(peer);
  }
  std::sort(peers.begin(), peers.end());
  return peers;
}

std::string WorkerSessions::name(const WorkerId& peer) const {
  auto w = sessions_.find(peer);
  return w == sessions_.end() ? "an unknown worker" : "worker " + w->second.hello.host() + " (" + w->second.id + ")";
}

v1::WorkerList WorkerSessions::list(const Scheduler& scheduler, double now) const {
  v1::WorkerList list;
  for (const auto& [peer, w] : sessions_) {
    v1::WorkerInfo* info = list.add_workers();
    info->set_id(w.id);
    info->set_host(w.hello.host());
    info->set_cores(w.hello.cores());
    info->set_memory_bytes(w.hello.memory_bytes());
    info->set_tasks_done(w.done);
    info->set_tasks_failed(w.failed);
    info->set_task_seconds(w.taskSeconds);
    info->set_wait_seconds(w.waitSeconds);
    info->set_idle_seconds(now - w.lastSeen);
    for (const Lease& l : scheduler.leasesOf(peer)) info->add_task_ids(l.task);
    for (const std::string& e : w.recentErrors) info->add_recent_errors(proto::utf8Text(e));
    info->set_running(uint32_t(info->task_ids_size()));
  }
  return list;
}

}  // namespace ribfarm::server
