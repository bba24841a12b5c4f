#include "server/Scheduler.h"

#include <algorithm>

#include "proto/SecureRandom.h"

namespace ribfarm::server {

Scheduler::Scheduler(SchedulerSettings settings) : settings_(settings), nextLeaseId_(std::max<uint64_t>(1, settings.firstLeaseId)) {}

void Scheduler::addJob(JobId job, int priority, int retries) {
  Job& j = jobs_[job];
  j.priority = priority;
  j.retries = retries < 0 ? settings_.defaultRetries : retries;
}

void Scheduler::addTask(TaskId task, JobId job, uint64_t attemptsUsed) {
  Task& t = tasks_[task];
  t.job = job;
  t.attempts = attemptsUsed;
  jobs_[job].pending.push_back(task);
  reconsiderAll_ = true;
}

void Scheduler::setPriority(JobId job, int priority) {
  if (auto j = jobs_.find(job); j != jobs_.end()) j->second.priority = priority;
}

void Scheduler::retryTask(TaskId task, JobId job, uint64_t attemptsUsed) {
  auto known = tasks_.find(task);
  if (known != tasks_.end() && (known->second.state == TaskState::Pending || known->second.state == TaskState::Running))
    return;  // queued or leased already
  Task& t = tasks_[task];  // a failed task restored after a restart is not known yet
  t.job = job;
  t.attempts = std::max(t.attempts, attemptsUsed);
  t.failures = 0;
  t.state = TaskState::Pending;
  jobs_[job].pending.push_back(task);
  reconsiderAll_ = true;
}

void Scheduler::release(Lease lease) {
  leases_.erase(lease.leaseId);
  if (auto w = workers_.find(lease.worker); w != workers_.end()) w->second.live.erase(lease.leaseId);
  if (auto t = tasks_.find(lease.task); t != tasks_.end())
    std::erase(t->second.liveLeases, lease.leaseId);
  if (auto j = jobs_.find(lease.job); j != jobs_.end()) --j->second.running;
}

std::vector<Lease> Scheduler::setJobState(JobId job, JobRunState state) {
  std::vector<Lease> revoked;
  auto j = jobs_.find(job);
  if (j == jobs_.end()) return revoked;
  j->second.state = state;
  if (state == JobRunState::Active) reconsiderAll_ = true;
  if (state != JobRunState::Cancelled) return revoked;
  for (auto it = leases_.begin(); it != leases_.end();) {
    Lease live = (it++)->second;
    if (live.job != job) continue;
    tasks_[live.task].state = TaskState::Failed;
    release(live);
    revoked.push_back(live);
  }
  j->second.pending.clear();
  return revoked;
}

std::vector<Lease> Scheduler::removeJob(JobId job) {
  std::vector<Lease> revoked = setJobState(job, JobRunState::Cancelled);
  for (auto it = tasks_.begin(); it != tasks_.end();)
    it = it->second.job == job ? tasks_.erase(it) : std::next(it);
  jobs_.erase(job);
  return revoked;
}

void Scheduler::addWorker(const WorkerId& worker, int slots) {
  Worker& w = workers_[worker];
  w.slots = w.credit = std::max(0, slots);
  slotsChanged(worker, w);
}

void Scheduler::slotsChanged(const WorkerId& id, const Worker& worker) {
  if (worker.credit > 0 && worker.slots - worker.credit < effectiveSlots(id)) {
    free_.insert(id);
    candidates_.insert(id);
  } else {
    free_.erase(id);
    candidates_.erase(id);
  }
}

std::vector<WorkerId> Scheduler::takeCandidates() {
  std::vector<WorkerId> out;
  if (reconsiderAll_)
    out.assign(free_.begin(), free_.end());
  else
    out.assign(candidates_.begin(), candidates_.end());
  candidates_.clear();
  reconsiderAll_ = false;
  return out;
}

void Scheduler::leaseExpired(const WorkerId& worker) {
  auto w = workers_.find(worker);
  if (w == workers_.end()) return;
  w->second.halvings = std::min(w->second.halvings + 1, 30);
  slotsChanged(worker, w->second);
}

int Scheduler::effectiveSlots(const WorkerId& worker) const {
  auto w = workers_.find(worker);
  return w == workers_.end() ? 0 : std::max(1, w->second.slots >> w->second.halvings);
}

std::vector<Scheduler::Lost> Scheduler::removeWorker(const WorkerId& worker, bool attemptsCount) {
  std::vector<Lost> lost;
  for (const Lease& l : leasesOf(worker)) {
    Task& t = tasks_[l.task];
    release(l);
    lost.push_back({l, attemptsCount ? failAttempt(t, l.task, worker, true) : requeue(t, l.task, true)});
  }
  workers_.erase(worker);
  free_.erase(worker);
  candidates_.erase(worker);
  reconsiderAll_ = true;  // fewer workers: a worker holding a task may prefetch another
  return lost;
}

Verdict Scheduler::failAttempt(Task& task, TaskId id, const WorkerId& worker, bool requeueFront) {
  Job& job = jobs_[task.job];
  ++task.failures;
  ++job.failuresBy[worker];
  if (task.liveLeases.empty() && task.failures > uint64_t(job.retries)) {
    task.state = TaskState::Failed;
    return {Verdict::Failed, {}, {}};
  }
  return requeue(task, id, requeueFront);
}

Verdict Scheduler::requeue(Task& task, TaskId id, bool requeueFront) {
  // A speculative copy still runs: it may yet finish the task.
  if (!task.liveLeases.empty()) return {Verdict::Retrying, {}, {}};
  Job& job = jobs_[task.job];
  task.state = TaskState::Pending;
  if (job.state != JobRunState::Cancelled) {
    if (requeueFront)
      job.pending.push_front(id);
    else
      job.pending.push_back(id);
    reconsiderAll_ = true;
  }
  return {Verdict::Retrying, {}, {}};
}

bool Scheduler::excluded(const WorkerId& worker, JobId job) const {
  auto j = jobs_.find(job);
  if (j == jobs_.end()) return false;
  auto f = j->second.failuresBy.find(worker);
  return f != j->second.failuresBy.end() && f->second >= settings_.excludeAfter;
}

Lease Scheduler::lease(TaskId id, Task& task, JobId job, const WorkerId& worker, double now) {
  task.state = TaskState::Running;
  ++task.attempts;
  Lease l{nextLeaseId_++, task.attempts, id, job, worker, now, proto::randomBytes(16)};
  task.liveLeases.push_back(l.leaseId);
  leases_[l.leaseId] = l;
  ++jobs_[job].running;
  Worker& w = workers_[worker];
  --w.credit;
  w.owed.insert(l.leaseId);
  w.live.insert(l.leaseId);
  slotsChanged(worker, w);
  return l;
}

std::optional<Lease> Scheduler::assign(const WorkerId& worker, double now) {
  auto w = workers_.find(worker);
  if (w == workers_.end() || w->second.credit <= 0) return std::nullopt;
  if (w->second.slots - w->second.credit >= effectiveSlots(worker)) return std::nullopt;
  Job* best = nullptr;
  JobId bestId = 0;
  for (auto& [id, job] : jobs_) {
    if (job.state != JobRunState::Active || job.pending.empty() || excluded(worker, id)) continue;
    if (!best || job.priority > best->priority || (job.priority == best->priority && job.running < best->running)) {
      best = &job;
      bestId = id;
    }
  }
  if (!best) return speculate(worker, now);
  // A worker renders its tasks one after another: a second one it holds is a prefetch,
  // fetched while the first renders. The last tasks are not prefetched, so none waits in a
  // busy worker's queue while another worker sits idle; they go to whichever frees up first.
  const bool holdsOne = w->second.credit < w->second.slots;  // results it still owes, revoked ones too
  if (holdsOne && pendingFor(worker) <= workers_.size()) return std::nullopt;
  TaskId id = best->pending.front();
  best->pending.pop_front();
  return lease(id, tasks_[id], bestId, worker, now);
}

std::optional<Lease> Scheduler::speculate(const WorkerId& worker, double now) {
  // Only an idle worker speculates: it holds nothing, and nothing waits anywhere.
  if (!leasesOf(worker).empty()) return std::nullopt;
  for (const auto& entry : leases_) {  // by lease id: the oldest first
    const Lease& running = entry.second;
    Task& t = tasks_[running.task];
    const Job& job = jobs_[running.job];
    if (running.worker == worker || t.liveLeases.size() != 1 || job.state != JobRunState::Active ||
        excluded(worker, running.job) || job.finished == 0 ||
        now - running.started < 1.5 * job.seconds / job.finished)
      continue;
    return lease(running.task, t, running.job, worker, now);
  }
  return std::nullopt;
}

Verdict Scheduler::complete(const Lease& presented, bool ok, double now) {
  auto live = leases_.find(presented.leaseId);
  const bool matches = holds(presented);
  // A result for a lease the worker was given, even one revoked since, means it has finished
  // something: a slot is free.
  if (auto w = workers_.find(presented.worker);
      w != workers_.end() && (matches || live == leases_.end()) && w->second.owed.erase(presented.leaseId)) {
    ++w->second.credit;
    slotsChanged(presented.worker, w->second);
  }
  if (live == leases_.end())
    return {Verdict::Rejected, "lease " + std::to_string(presented.leaseId) + " is not live (expired, superseded or finished)", {}};
  const Lease lease = live->second;
  if (!matches)
    return {Verdict::Rejected,
            "lease " + std::to_string(presented.leaseId) + " does not match task " + std::to_string(presented.task) +
                " with fencing token " + std::to_string(presented.token),
            {}};
  Task& t = tasks_[lease.task];
  release(lease);
  if (ok) {
    if (auto w = workers_.find(lease.worker); w != workers_.end()) {
      w->second.halvings = 0;
      slotsChanged(lease.worker, w->second);
    }
    t.state = TaskState::Done;
    Job& job = jobs_[lease.job];
    ++job.finished;
    job.seconds += now - lease.started;
    Verdict v{Verdict::Accepted, {}, {}};
    for (uint64_t other : std::vector<uint64_t>(t.liveLeases)) {
      v.superseded.push_back(leases_.at(other));
      release(leases_.at(other));
    }
    return v;
  }
  return failAttempt(t, lease.task, lease.worker, false);
}

bool Scheduler::holds(const Lease& presented) const {
  auto live = leases_.find(presented.leaseId);
  return live != leases_.end() && live->second.task == presented.task && live->second.token == presented.token &&
         live->second.worker == presented.worker && live->second.secret == presented.secret;
}

std::vector<Scheduler::Unrunnable> Scheduler::failUnrunnable(double now, double grace) {
  std::vector<Unrunnable> out;
  for (auto& [id, job] : jobs_) {
    const bool blocked = job.state == JobRunState::Active && !job.pending.empty() && !workers_.empty() &&
                         std::all_of(workers_.begin(), workers_.end(), [&, jobId = id](const auto& w) { return excluded(w.first, jobId); });
    if (!blocked) {
      job.blockedSince.reset();
      continue;
    }
    if (!job.blockedSince) job.blockedSince = now;
    if (now - *job.blockedSince < grace) continue;
    Unrunnable u{id, {job.pending.begin(), job.pending.end()}, {}};
    for (const auto& w : workers_) u.excludedWorkers.push_back(w.first);
    for (TaskId t : u.tasks) tasks_[t].state = TaskState::Failed;
    job.pending.clear();
    job.blockedSince.reset();
    out.push_back(std::move(u));
  }
  return out;
}

size_t Scheduler::pendingFor(const WorkerId& worker) const {
  size_t n = 0;
  for (const auto& [id, job] : jobs_)
    if (job.state == JobRunState::Active && !excluded(worker, id)) n += job.pending.size();
  return n;
}

size_t Scheduler::pendingTasks() const {
  size_t n = 0;
  for (const auto& entry : jobs_) n += entry.second.pending.size();
  return n;
}

std::vector<Lease> Scheduler::leasesOf(const WorkerId& worker) const {
  std::vector<Lease> out;
  if (auto w = workers_.find(worker); w != workers_.end())
    for (uint64_t id : w->second.live) out.push_back(leases_.at(id));
  return out;
}

std::vector<Lease> Scheduler::liveLeases(TaskId task) const {
  std::vector<Lease> out;
  if (auto t = tasks_.find(task); t != tasks_.end())
    for (uint64_t id : t->second.liveLeases) out.push_back(leases_.at(id));
  return out;
}

uint64_t Scheduler::attempts(TaskId task) const {
  auto t = tasks_.find(task);
  return t == tasks_.end() ? 0 : t->second.attempts;
}

}  // namespace ribfarm::server
