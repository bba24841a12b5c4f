#pragma once
// The coordinator's durable state: jobs, frames, tasks, attempts and the blob index, in an
// SQLite file or on a PostgreSQL server (StateDatabase.h). Every change is written before the
// coordinator acts on it, inside one transaction per turn of its event loop, so a coordinator
// killed at any moment restarts from here without re-rendering a finished frame.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/Scheduler.h"
#include "server/StateDatabase.h"
#include "server/WorkStates.h"

namespace ribfarm::server {

struct JobRecord {
  JobId id = 0;
  std::string name;
  int priority = 0;
  JobState state = JobState::Queued;
  std::string outDir, video, sourceName;
  std::string error;  // why it failed
  std::string log;    // intake diagnostics
  int retries = 3;
  double created = 0;  // seconds since the epoch
  bool noop = false;   // a dispatch benchmark's job: nothing rendered or written
  bool receiving = false;  // its RIB is still arriving on the raw port: more frames may come
  double ended = 0;  // seconds since the epoch when it finished; 0 until then
  double taskSeconds = 0;  // its own --max-task-seconds (submit --max-task-seconds); 0: the coordinator's
  // While it waits for storage: what clients read instead of `error` ("paused: ...",
  // StoragePause.h). Apart from `error`, so a failure meanwhile is not lost with the pause.
  std::string storagePause;
  bool finished() const { return server::finished(state); }
};

struct FrameRecord {
  JobId job = 0;
  int number = 0;
  FrameState state = FrameState::Pending;
  std::string task;   // serialized TaskOffer: the frame's RIB and files, shared by its tasks
  std::string written;  // the files written, one a line
  // The files it reads that earlier frames of its job write, "FRAME PATH" a line; each is in
  // `task`'s files once its frame is written (FrameDependencies.h).
  std::string inputs;
};

struct TaskRecord {
  TaskId id = 0;
  JobId job = 0;
  int frame = 0;
  std::array<float, 4> crop{0, 1, 0, 1};
  TaskState state = TaskState::Pending;
  uint64_t attempts = 0;
  std::string tile;  // path of the returned tile, until the frame is written
};

struct AttemptRecord {
  uint64_t leaseId = 0;
  TaskId task = 0;
  uint64_t token = 0;
  std::string worker;
  AttemptOutcome outcome = AttemptOutcome::Running;
  std::string error;
};

// What a job's frames and tasks came to, counted in the database (a finished job's summary).
struct JobCounts {
  int frames = 0, framesDone = 0, framesFailed = 0;
  int tasks = 0, tasksDone = 0;  // done: the task's tile arrived, or its frame was written
};

class StateStore {
 public:
  // Every failure throws farm::StorageFault naming the database, the statement and its reason.
  explicit StateStore(std::unique_ptr<StateDatabase> database);
  // The database at `location` (openStateDatabase): a postgresql:// URI or an SQLite file.
  explicit StateStore(const std::string& location, const std::string& session = "ribfarm-coordinator")
      : StateStore(openStateDatabase(location, session)) {}

  const std::string& name() const { return db_->name(); }
  void begin() { db_->begin(); }
  void commit() { db_->commit(); }
  void rollback() noexcept { db_->rollback(); }

  JobId addJob(const JobRecord& job);  // returns its new id
  void updateJob(const JobRecord& job);
  void addFrame(const FrameRecord& frame);
  void updateFrame(const FrameRecord& frame);  // its state and written files
  void updateFrameOffer(const FrameRecord& frame);  // its task, when a produced file joins it
  TaskId addTask(const TaskRecord& task);
  void updateTask(const TaskRecord& task);
  void addAttempt(const AttemptRecord& attempt);
  void finishAttempt(uint64_t leaseId, AttemptOutcome outcome, const std::string& error);
  // Attempts still "running" with a lease id below `belowLease` are lost, for `why`: their
  // leases died with the process (a restart) or with the state the coordinator dropped.
  void expireRunningAttempts(uint64_t belowLease, const std::string& why);
  void addBlob(const std::string& hash, uint64_t size);
  // The files jobs write (frames, videos), by their resolved path: a path has one owner.
  std::optional<JobId> outputOwner(const std::string& path);
  void claimOutput(const std::string& path, JobId job);  // kept when another job has it
  void releaseOutputs(JobId job);
  void removeBlob(const std::string& hash);
  size_t blobRows();

  std::vector<JobRecord> jobs();
  std::vector<FrameRecord> frames();
  std::vector<TaskRecord> tasks();
  std::vector<AttemptRecord> attempts();
  // One job's records, for a job the coordinator no longer keeps in memory.
  std::optional<JobRecord> job(JobId id);
  std::vector<FrameRecord> frames(JobId job);
  std::vector<TaskRecord> tasks(JobId job);
  std::vector<AttemptRecord> attempts(JobId job);
  std::map<JobId, JobCounts> jobCounts();
  uint64_t maxLeaseId();
  // PostgreSQL only: the leader lease's epoch (LeaderLease.h), its row share-locked to the
  // turn's end, so a takeover waits for the turn and a turn after a takeover sees it.
  uint64_t leaderEpoch();

 private:
  // A row's state column as its enum; `sql` names the statement when the text is none.
  template <class State>
  State state(const StateRow& row, int column, std::optional<State> (*parse)(std::string_view), const char* sql) const;
  JobRecord jobRow(const StateRow& row, const char* sql) const;
  FrameRecord frameRow(const StateRow& row, const char* sql) const;
  TaskRecord taskRow(const StateRow& row, const char* sql) const;
  AttemptRecord attemptRow(const StateRow& row, const char* sql) const;
  // Every row of `sql` read by `row`; `job` binds the query's one parameter when given.
  template <class Record>
  std::vector<Record> rows(const char* sql, Record (StateStore::*row)(const StateRow&, const char*) const,
                           std::optional<JobId> job = {});

  std::unique_ptr<StateDatabase> db_;
};

}  // namespace ribfarm::server
