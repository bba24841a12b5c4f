#include "server/StateStore.h"

#include <algorithm>
#include <cstdint>
#include <string_view>

#include "farm/StorageFault.h"
#include "server/StateSchema.h"

namespace ribfarm::server {

// The SQL below reads the same in SQLite and PostgreSQL: $N parameters, RETURNING for new
// ids, ON CONFLICT DO NOTHING, and sums of CASE (PostgreSQL sums no booleans).

namespace {

StateText text(JobState s) { return {toText(s)}; }
StateText text(TaskState s) { return {toText(s)}; }
StateText text(AttemptOutcome s) { return {toText(s)}; }

}  // namespace

StateStore::StateStore(std::unique_ptr<StateDatabase> database) : db_(std::move(database)) {}

JobId StateStore::addJob(const JobRecord& j) {
  JobId id = 0;
  db_->run("INSERT INTO jobs(name, priority, state, out_dir, video, source_name, error, log, retries, created, noop, "
           "receiving, ended, task_seconds, storage_pause) VALUES($1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$11,$12,$13,$14,$15) "
           "RETURNING id",
           {j.name, int64_t(j.priority), text(j.state), j.outDir, j.video, j.sourceName, j.error, j.log,
            int64_t(j.retries), j.created, int64_t(j.noop), int64_t(j.receiving), j.ended, j.taskSeconds, j.storagePause},
           [&](const StateRow& row) { id = JobId(row.integer(0)); });
  return id;
}

void StateStore::updateJob(const JobRecord& j) {
  db_->run("UPDATE jobs SET state=$1, error=$2, log=$3, priority=$4, receiving=$5, ended=$6, storage_pause=$7 "
           "WHERE id=$8",
           {text(j.state), j.error, j.log, int64_t(j.priority), int64_t(j.receiving), j.ended, j.storagePause,
            int64_t(j.id)});
}

void StateStore::addFrame(const FrameRecord& f) {
  db_->run("INSERT INTO frames(job, number, state, task, written, inputs) VALUES($1,$2,$3,$4,$5,$6)",
           {int64_t(f.job), int64_t(f.number), text(f.state), f.task, f.written, f.inputs});
}

void StateStore::updateFrameOffer(const FrameRecord& f) {
  db_->run("UPDATE frames SET task=$1 WHERE job=$2 AND number=$3", {f.task, int64_t(f.job), int64_t(f.number)});
}

void StateStore::updateFrame(const FrameRecord& f) {
  db_->run("UPDATE frames SET state=$1, written=$2 WHERE job=$3 AND number=$4",
           {text(f.state), f.written, int64_t(f.job), int64_t(f.number)});
}

TaskId StateStore::addTask(const TaskRecord& t) {
  TaskId id = 0;
  db_->run("INSERT INTO tasks(job, frame, crop_xmin, crop_xmax, crop_ymin, crop_ymax, state, attempts, tile) "
           "VALUES($1,$2,$3,$4,$5,$6,$7,$8,$9) RETURNING id",
           {int64_t(t.job), int64_t(t.frame), double(t.crop[0]), double(t.crop[1]), double(t.crop[2]),
            double(t.crop[3]), text(t.state), int64_t(t.attempts), t.tile},
           [&](const StateRow& row) { id = TaskId(row.integer(0)); });
  return id;
}

void StateStore::updateTask(const TaskRecord& t) {
  db_->run("UPDATE tasks SET state=$1, attempts=$2, tile=$3 WHERE id=$4",
           {text(t.state), int64_t(t.attempts), t.tile, int64_t(t.id)});
}

void StateStore::addAttempt(const AttemptRecord& a) {
  db_->run("INSERT INTO attempts(lease, task, token, worker, outcome, error) VALUES($1,$2,$3,$4,$5,$6)",
           {int64_t(a.leaseId), int64_t(a.task), int64_t(a.token), a.worker, text(a.outcome), a.error});
}

void StateStore::finishAttempt(uint64_t leaseId, AttemptOutcome outcome, const std::string& error) {
  db_->run("UPDATE attempts SET outcome=$1, error=$2 WHERE lease=$3", {text(outcome), error, int64_t(leaseId)});
}

void StateStore::expireRunningAttempts(uint64_t belowLease, const std::string& why) {
  db_->run("UPDATE attempts SET outcome=$1, error=$2 WHERE outcome=$3 AND lease<$4",
           {text(AttemptOutcome::Lost), why, text(AttemptOutcome::Running),
            int64_t(std::min<uint64_t>(belowLease, uint64_t(INT64_MAX)))});
}

void StateStore::addBlob(const std::string& hash, uint64_t size) {
  db_->run("INSERT INTO blobs(hash, size) VALUES($1,$2) ON CONFLICT DO NOTHING", {hash, int64_t(size)});
}

std::optional<JobId> StateStore::outputOwner(const std::string& path) {
  std::optional<JobId> owner;
  db_->run("SELECT job FROM outputs WHERE path=$1", {path}, [&](const StateRow& row) { owner = JobId(row.integer(0)); });
  return owner;
}

void StateStore::claimOutput(const std::string& path, JobId job) {
  db_->run("INSERT INTO outputs(path, job) VALUES($1,$2) ON CONFLICT DO NOTHING", {path, int64_t(job)});
}

void StateStore::removeBlob(const std::string& hash) { db_->run("DELETE FROM blobs WHERE hash=$1", {hash}); }

size_t StateStore::blobRows() {
  size_t n = 0;
  db_->run("SELECT COUNT(*) FROM blobs", {}, [&](const StateRow& row) { n = size_t(row.integer(0)); });
  return n;
}

void StateStore::releaseOutputs(JobId job) { db_->run("DELETE FROM outputs WHERE job=$1", {int64_t(job)}); }

// The CHECK keeps other texts out; one that is there anyway is the database's damage.
template <class State>
State StateStore::state(const StateRow& row, int column, std::optional<State> (*parse)(std::string_view),
                        const char* sql) const {
  const std::string stored = row.bytes(column);
  if (std::optional<State> s = parse(stored)) return *s;
  throw farm::StorageFault("state database " + db_->name() + ": " + sql + ": no state is called \"" + stored + "\"");
}

JobRecord StateStore::jobRow(const StateRow& r, const char* sql) const {
  return {JobId(r.integer(0)), r.bytes(1), int(r.integer(2)), state(r, 3, parseJobState, sql), r.bytes(4),
          r.bytes(5), r.bytes(6), r.bytes(7), r.bytes(8), int(r.integer(9)), r.real(10), r.integer(11) != 0,
          r.integer(12) != 0, r.real(13), r.real(14), r.bytes(15)};
}

FrameRecord StateStore::frameRow(const StateRow& r, const char* sql) const {
  return {JobId(r.integer(0)), int(r.integer(1)), state(r, 2, parseTaskState, sql), r.bytes(3), r.bytes(4), r.bytes(5)};
}

TaskRecord StateStore::taskRow(const StateRow& r, const char* sql) const {
  return {TaskId(r.integer(0)), JobId(r.integer(1)), int(r.integer(2)),
          {float(r.real(3)), float(r.real(4)), float(r.real(5)), float(r.real(6))}, state(r, 7, parseTaskState, sql),
          uint64_t(r.integer(8)), r.bytes(9)};
}

AttemptRecord StateStore::attemptRow(const StateRow& r, const char* sql) const {
  return {uint64_t(r.integer(0)), TaskId(r.integer(1)), uint64_t(r.integer(2)), r.bytes(3),
          state(r, 4, parseAttemptOutcome, sql), r.bytes(5)};
}

template <class Record>
std::vector<Record> StateStore::rows(const char* sql, Record (StateStore::*row)(const StateRow&, const char*) const,
                                     std::optional<JobId> job) {
  std::vector<Record> out;
  const auto read = [&](const StateRow& r) { out.push_back((this->*row)(r, sql)); };
  if (job) db_->run(sql, {int64_t(*job)}, read);
  else db_->run(sql, {}, read);
  return out;
}

std::vector<JobRecord> StateStore::jobs() {
  return rows("SELECT " RIBFARM_JOB_COLUMNS " FROM jobs ORDER BY id", &StateStore::jobRow);
}

std::vector<FrameRecord> StateStore::frames() {
  return rows("SELECT " RIBFARM_FRAME_COLUMNS " FROM frames ORDER BY job, number", &StateStore::frameRow);
}

std::vector<TaskRecord> StateStore::tasks() {
  return rows("SELECT " RIBFARM_TASK_COLUMNS " FROM tasks ORDER BY id", &StateStore::taskRow);
}

std::vector<AttemptRecord> StateStore::attempts() {
  return rows("SELECT " RIBFARM_ATTEMPT_COLUMNS " FROM attempts ORDER BY lease", &StateStore::attemptRow);
}

std::optional<JobRecord> StateStore::job(JobId id) {
  static constexpr const char* sql = "SELECT " RIBFARM_JOB_COLUMNS " FROM jobs WHERE id=$1";
  std::optional<JobRecord> out;
  db_->run(sql, {int64_t(id)}, [&](const StateRow& r) { out = jobRow(r, sql); });
  return out;
}

std::vector<FrameRecord> StateStore::frames(JobId job) {
  return rows("SELECT " RIBFARM_FRAME_COLUMNS " FROM frames WHERE job=$1 ORDER BY number", &StateStore::frameRow, job);
}

std::vector<TaskRecord> StateStore::tasks(JobId job) {
  return rows("SELECT " RIBFARM_TASK_COLUMNS " FROM tasks WHERE job=$1 ORDER BY id", &StateStore::taskRow, job);
}

std::vector<AttemptRecord> StateStore::attempts(JobId job) {
  return rows("SELECT " RIBFARM_ATTEMPT_COLUMNS " FROM attempts WHERE task IN (SELECT id FROM tasks WHERE job=$1) "
              "ORDER BY lease",
              &StateStore::attemptRow, job);
}

std::map<JobId, JobCounts> StateStore::jobCounts() {
  std::map<JobId, JobCounts> out;
  db_->run("SELECT job, COUNT(*), SUM(CASE WHEN state=$1 THEN 1 ELSE 0 END), SUM(CASE WHEN state=$2 THEN 1 ELSE 0 END) "
           "FROM frames GROUP BY job",
           {text(FrameState::Done), text(FrameState::Failed)}, [&](const StateRow& r) {
             JobCounts& c = out[JobId(r.integer(0))];
             c.frames = int(r.integer(1));
             c.framesDone = int(r.integer(2));
             c.framesFailed = int(r.integer(3));
           });
  db_->run("SELECT t.job, COUNT(*), SUM(CASE WHEN t.state=$1 OR f.state=$1 THEN 1 ELSE 0 END) FROM tasks t "
           "JOIN frames f ON f.job=t.job AND f.number=t.frame GROUP BY t.job",
           {text(TaskState::Done)}, [&](const StateRow& r) {
             JobCounts& c = out[JobId(r.integer(0))];
             c.tasks = int(r.integer(1));
             c.tasksDone = int(r.integer(2));
           });
  return out;
}

uint64_t StateStore::maxLeaseId() {
  uint64_t lease = 0;
  db_->run("SELECT COALESCE(MAX(lease), 0) FROM attempts", {}, [&](const StateRow& r) { lease = uint64_t(r.integer(0)); });
  return lease;
}

uint64_t StateStore::leaderEpoch() {
  uint64_t epoch = 0;
  // KEY SHARE: renewals (updates of other columns) go on; a takeover's FOR UPDATE waits.
  db_->run("SELECT epoch FROM coordinator_leader WHERE id=1 FOR KEY SHARE", {},
           [&](const StateRow& r) { epoch = uint64_t(r.integer(0)); });
  return epoch;
}

}  // namespace ribfarm::server
