#pragma once
// Which task runs where, without sockets or clocks: the coordinator tells it what happened
// (a worker came, went, asked for work, returned a result) and it answers with leases and
// verdicts. Every lease carries a lease id (unique in the coordinator's life and beyond a
// restart), a fencing token (the task's attempt count) and a random secret; a result is
// accepted only for the live lease of the task, from its worker with its secret, and only
// until the task is done, so each task completes exactly once however late results arrive. When a job has nothing left to start, an idle worker
// re-runs one of its straggling tasks speculatively (a second lease); the first valid result
// wins and supersedes the other lease. Time comes in as seconds from the caller's clock.
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ribfarm::server {

using JobId = uint64_t;
using TaskId = uint64_t;
using WorkerId = std::string;

struct Lease {
  uint64_t leaseId = 0;
  uint64_t token = 0;  // fencing token: the attempt number of the task
  TaskId task = 0;
  JobId job = 0;
  WorkerId worker;
  double started = 0;  // the caller's clock at assign()
  // 128 random bits only the lease's worker is told: lease ids and fencing tokens can be
  // guessed, so a result counts only when it brings these back.
  std::string secret;
};

struct Verdict {
  enum Kind {
    Accepted,  // the task is done
    Rejected,  // not a live lease of the task: thrown away
    Retrying,  // the attempt failed; the task is queued again (or its other lease goes on)
    Failed,    // the attempt failed and no retries are left
  } kind;
  std::string reason;  // for Rejected
  std::vector<Lease> superseded;  // Accepted: the task's other live lease, now revoked
};

enum class JobRunState { Active, Paused, Cancelled };

struct SchedulerSettings {
  int defaultRetries = 3;     // attempts after the first
  int excludeAfter = 3;       // failures of one job's tasks before a worker is kept off that job
  uint64_t firstLeaseId = 1;  // above every lease id handed out before a restart
};

class Scheduler {
 public:
  explicit Scheduler(SchedulerSettings settings = {});

  // Jobs and their tasks. `retries` < 0 takes the default. A task restored after a restart
  // brings the attempts it has used.
  void addJob(JobId job, int priority, int retries = -1);
  void addTask(TaskId task, JobId job, uint64_t attemptsUsed = 0);
  // Pause keeps running tasks running but starts no more; cancel also revokes the leases,
  // whose results are then rejected. Each returns the leases it revoked.
  std::vector<Lease> setJobState(JobId job, JobRunState state);
  bool hasJob(JobId job) const { return jobs_.count(job) != 0; }
  // The job's tasks start in this priority's place from the next assignment on.
  void setPriority(JobId job, int priority);
  // A failed (or done, its tile lost) task is pending again with its retries renewed; its
  // attempts go on counting, so fencing tokens keep rising.
  void retryTask(TaskId task, JobId job, uint64_t attemptsUsed);
  // Forgets the job; returns the leases it revoked (as a cancel does).
  std::vector<Lease> removeJob(JobId job);

  // Workers. `slots`: tasks it takes at once; each result it returns frees one. Removing a worker expires its leases: their
  // tasks go back to the front of their queues (or fail, with no retries left). A worker that
  // left by saying so (`attemptsCount` false) costs its tasks no attempt.
  void addWorker(const WorkerId& worker, int slots);
  struct Lost {
    Lease lease;
    Verdict verdict;
  };
  std::vector<Lost> removeWorker(const WorkerId& worker, bool attemptsCount = true);
  bool hasWorker(const WorkerId& worker) const { return workers_.count(worker) != 0; }
  // A lease of `worker` expired (--max-task-seconds): the slots it may use at once halve (1 at
  // least) until a result of it is accepted, so a worker that takes tasks and never finishes
  // them holds fewer and fewer.
  void leaseExpired(const WorkerId& worker);
  int effectiveSlots(const WorkerId& worker) const;

  // The next task for `worker`, when it has a free slot and some job may use it: the highest
  // priority first, then the job with the fewest running tasks (fair share), then the oldest.
  // With nothing pending anywhere, a speculative second lease on the oldest running task of
  // another worker, once it has run 1.5 times as long as the job's finished tasks took on
  // average (a straggler, not just the last task). A worker already holding a task gets
  // another only while more tasks it may take are pending than there are workers.
  std::optional<Lease> assign(const WorkerId& worker, double now = 0);
  // The workers worth asking assign() about now: those with a free slot that something
  // changed for since they were last taken (a slot freed, joined; any free worker when
  // tasks were queued, a job resumed or a worker left). Taking them clears the marks, so a
  // dispatch turn costs what changed, not the fleet. A worker left out would get nothing.
  std::vector<WorkerId> takeCandidates();
  // Every worker with a free slot is a candidate again: what the scheduler cannot see coming
  // (time passing, which makes a running task a straggler to copy).
  void reconsiderAll() { reconsiderAll_ = true; }

  // A result for `presented`; it frees one of the worker's slots when the lease is one the
  // worker still owes a result for (live, or revoked since), so made-up results earn no
  // slots. A failure's text is the caller's to keep with the attempt.
  Verdict complete(const Lease& presented, bool ok, double now = 0);
  // True when `presented` is a live lease as handed out (worker, task, token and secret):
  // what complete() would count, asked before the result's payload is looked at.
  bool holds(const Lease& presented) const;

  // Pending tasks that no worker will ever take: every connected worker is excluded from
  // their job, and has been for `grace` seconds (the time a joining worker has to show up,
  // the heartbeat expiry). They fail, with no attempt, and come back by job with the workers
  // that excluded it. With no worker connected, tasks wait: a farm may start empty.
  struct Unrunnable {
    JobId job = 0;
    std::vector<TaskId> tasks;
    std::vector<WorkerId> excludedWorkers;
  };
  std::vector<Unrunnable> failUnrunnable(double now, double grace);

  // Queries.
  size_t pendingTasks() const;
  size_t runningTasks() const { return leases_.size(); }
  std::vector<Lease> leasesOf(const WorkerId& worker) const;
  std::vector<Lease> liveLeases(TaskId task) const;
  uint64_t attempts(TaskId task) const;
  bool excluded(const WorkerId& worker, JobId job) const;
  uint64_t nextLeaseId() const { return nextLeaseId_; }

 private:
  enum class TaskState { Pending, Running, Done, Failed };
  struct Task {
    JobId job = 0;
    TaskState state = TaskState::Pending;
    uint64_t attempts = 0;  // leases handed out
    uint64_t failures = 0;
    std::vector<uint64_t> liveLeases;  // one, or two while a speculative copy runs
  };
  struct Job {
    int priority = 0;
    int retries = 3;
    JobRunState state = JobRunState::Active;
    std::deque<TaskId> pending;
    int running = 0;
    std::map<WorkerId, int> failuresBy;
    int finished = 0;  // tasks done, and the seconds they took in all
    double seconds = 0;
    std::optional<double> blockedSince;  // when every connected worker became excluded
  };
  struct Worker {
    int slots = 0;
    int credit = 0;  // slots free: each lease takes one, its result gives it back
    int halvings = 0;  // leases of it that expired since its last accepted result
    std::set<uint64_t> owed;  // leases handed to it whose results have not come
    std::set<uint64_t> live;  // its live leases, by id
  };

  Verdict failAttempt(Task& task, TaskId id, const WorkerId& worker, bool requeueFront);
  // The task back in its job's queue (unless a speculative copy still runs it).
  Verdict requeue(Task& task, TaskId id, bool requeueFront);
  void release(Lease lease);  // by value: the caller may pass the stored lease it erases
  // After a change to the worker's slots: in or out of free_, and a candidate when free.
  void slotsChanged(const WorkerId& id, const Worker& worker);
  Lease lease(TaskId id, Task& task, JobId job, const WorkerId& worker, double now);
  std::optional<Lease> speculate(const WorkerId& worker, double now);
  size_t pendingFor(const WorkerId& worker) const;  // in active jobs it is not excluded from

  SchedulerSettings settings_;
  uint64_t nextLeaseId_;
  std::map<JobId, Job> jobs_;
  std::map<TaskId, Task> tasks_;
  std::map<WorkerId, Worker> workers_;
  std::map<uint64_t, Lease> leases_;  // live leases by id
  std::set<WorkerId> free_;  // workers with a free slot (credit left, under their effective slots)
  std::set<WorkerId> candidates_;  // of free_, the ones that changed since takeCandidates()
  bool reconsiderAll_ = false;  // every free worker is a candidate
};

}  // namespace ribfarm::server
