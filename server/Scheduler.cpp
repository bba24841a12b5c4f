#include "Scheduler.h"

#include <algorithm>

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
}

void Scheduler::release(const Lease& lease) {
  leases_.erase(lease.leaseId);
  if (auto j = jobs_.find(lease.job); j != jobs_.end()) --j->second.running;
}

std::vector<Lease> Scheduler::setJobState(JobId job, JobRunState state) {
  std::vector<Lease> revoked;
  auto j = jobs_.find(job);
  if (j == jobs_.end()) return revoked;
  j->second.state = state;
  if (state != JobRunState::Cancelled) return revoked;
  for (auto it = leases_.begin(); it != leases_.end();) {
    Lease lease = (it++)->second;
    if (lease.job != job) continue;
    tasks_[lease.task].liveLease = 0;
    tasks_[lease.task].state = TaskState::Failed;
    release(lease);
    revoked.push_back(lease);
  }
  j->second.pending.clear();
  return revoked;
}

void Scheduler::removeJob(JobId job) {
  setJobState(job, JobRunState::Cancelled);
  for (auto it = tasks_.begin(); it != tasks_.end();)
    it = it->second.job == job ? tasks_.erase(it) : std::next(it);
  jobs_.erase(job);
}

void Scheduler::addWorker(const WorkerId& worker, int slots) { workers_[worker].credit = std::max(0, slots); }

std::vector<Scheduler::Lost> Scheduler::removeWorker(const WorkerId& worker) {
  std::vector<Lost> lost;
  for (const Lease& lease : leasesOf(worker)) {
    Task& t = tasks_[lease.task];
    release(lease);
    t.liveLease = 0;
    lost.push_back({lease, failAttempt(t, lease.task, worker, true)});
  }
  workers_.erase(worker);
  return lost;
}

Verdict Scheduler::failAttempt(Task& task, TaskId id, const WorkerId& worker, bool requeueFront) {
  Job& job = jobs_[task.job];
  ++task.failures;
  ++job.failuresBy[worker];
  if (task.failures > uint64_t(job.retries)) {
    task.state = TaskState::Failed;
    return {Verdict::Failed, {}};
  }
  task.state = TaskState::Pending;
  if (job.state != JobRunState::Cancelled) {
    if (requeueFront)
      job.pending.push_front(id);
    else
      job.pending.push_back(id);
  }
  return {Verdict::Retrying, {}};
}

bool Scheduler::excluded(const WorkerId& worker, JobId job) const {
  auto j = jobs_.find(job);
  if (j == jobs_.end()) return false;
  auto f = j->second.failuresBy.find(worker);
  return f != j->second.failuresBy.end() && f->second >= settings_.excludeAfter;
}

std::optional<Lease> Scheduler::assign(const WorkerId& worker) {
  auto w = workers_.find(worker);
  if (w == workers_.end() || w->second.credit <= 0) return std::nullopt;
  Job* best = nullptr;
  JobId bestId = 0;
  for (auto& [id, job] : jobs_) {
    if (job.state != JobRunState::Active || job.pending.empty() || excluded(worker, id)) continue;
    if (!best || job.priority > best->priority || (job.priority == best->priority && job.running < best->running)) {
      best = &job;
      bestId = id;
    }
  }
  if (!best) return std::nullopt;
  TaskId id = best->pending.front();
  best->pending.pop_front();
  Task& t = tasks_[id];
  t.state = TaskState::Running;
  ++t.attempts;
  Lease lease{nextLeaseId_++, t.attempts, id, bestId, worker};
  t.liveLease = lease.leaseId;
  leases_[lease.leaseId] = lease;
  ++best->running;
  --w->second.credit;
  return lease;
}

Verdict Scheduler::complete(const Lease& presented, bool ok) {
  // Any result, even a rejected one, means the worker has finished something: a slot is free.
  if (auto w = workers_.find(presented.worker); w != workers_.end()) ++w->second.credit;
  auto live = leases_.find(presented.leaseId);
  if (live == leases_.end()) return {Verdict::Rejected, "lease " + std::to_string(presented.leaseId) + " is not live (expired, superseded or finished)"};
  const Lease lease = live->second;
  if (lease.task != presented.task || lease.token != presented.token || lease.worker != presented.worker)
    return {Verdict::Rejected, "lease " + std::to_string(presented.leaseId) + " does not match task " +
                                   std::to_string(presented.task) + " with fencing token " + std::to_string(presented.token)};
  Task& t = tasks_[lease.task];
  release(lease);
  t.liveLease = 0;
  if (ok) {
    t.state = TaskState::Done;
    return {Verdict::Accepted, {}};
  }
  return failAttempt(t, lease.task, lease.worker, false);
}

size_t Scheduler::pendingTasks() const {
  size_t n = 0;
  for (const auto& entry : jobs_) n += entry.second.pending.size();
  return n;
}

std::vector<Lease> Scheduler::leasesOf(const WorkerId& worker) const {
  std::vector<Lease> out;
  for (const auto& entry : leases_)
    if (entry.second.worker == worker) out.push_back(entry.second);
  return out;
}

std::optional<Lease> Scheduler::liveLease(TaskId task) const {
  auto t = tasks_.find(task);
  if (t == tasks_.end() || t->second.liveLease == 0) return std::nullopt;
  return leases_.at(t->second.liveLease);
}

uint64_t Scheduler::attempts(TaskId task) const {
  auto t = tasks_.find(task);
  return t == tasks_.end() ? 0 : t->second.attempts;
}

}  // namespace ribfarm::server
