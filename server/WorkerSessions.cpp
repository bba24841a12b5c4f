#include "server/WorkerSessions.h"

#include <algorithm>

#include "proto/Wire.h"

namespace ribfarm::server {
namespace v1 = ribfarm::v1;

WorkerSessions::WorkerSessions(double heartbeatSeconds, int liveness, double now)
    : heartbeatSeconds_(heartbeatSeconds), liveness_(liveness), lastHeartbeat_(now) {}

const WorkerSession& WorkerSessions::join(const WorkerId& peer, const v1::WorkerHello& hello, std::string id,
                                          double now) {
  WorkerSession& w = sessions_[peer];
  w = WorkerSession{};
  w.id = std::move(id);
  w.hello = hello;
  w.hello.set_host(proto::peerText(hello.host()));
  w.hello.set_version(proto::peerText(hello.version(), 64));
  w.hello.set_slots(std::clamp(hello.slots(), 1u, kMaxSlots));
  w.lastSeen = now;
  return w;
}

void WorkerSessions::leave(const WorkerId& peer) { sessions_.erase(peer); }

void WorkerSessions::heard(const WorkerId& peer, double now) {
  if (auto w = sessions_.find(peer); w != sessions_.end()) w->second.lastSeen = now;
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
  for (const auto& [peer, w] : sessions_)
    if (now - w.lastSeen > expirySeconds()) peers.push_back(peer);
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
