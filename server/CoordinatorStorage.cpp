// The coordinator's answer to a full or failing disk (issue 5, "Disk full on the
// coordinator"): the jobs that need the storage pause with an error naming what failed
// (state database or frame file, its path, the system's reason), what was committed and
// written stays, the coordinator keeps serving, and `ribfarm resume JOB` goes on once
// there is space again.
#include "farm/StorageFault.h"
#include "proto/Wire.h"
#include "server/Coordinator.h"
#include "server/StoragePause.h"

namespace ribfarm::server {
namespace v1 = ribfarm::v1;

void Coordinator::pauseForStorage(JobEntry& job, const std::string& what) {
  if (job.record.finished()) return;
  scheduler_.setJobState(job.record.id, JobRunState::Paused);
  server::pauseForStorage(job.record, what);
  store_->updateJob(job.record);
  log("job " + std::to_string(job.record.id) + " " + job.record.storagePause);
}

void Coordinator::storageFailed(const std::string& what, const std::string& requester) {
  store_->rollback();
  log("storage failed, the turn is rolled back: " + what);
  // What the turn would have answered: offers and verdicts named leases and results the
  // rollback took back, so they go nowhere; a job request is answered "not applied"; the
  // rest (status, worker lists, blobs, heartbeats) read nothing the rollback changed.
  std::vector<std::pair<std::string, v1::Envelope>> answers;
  answers.swap(outbox_);
  auto notApplied = [&](const std::string& peer, uint64_t job) {
    v1::Envelope e;
    e.mutable_reply()->set_job_id(job);
    e.mutable_reply()->set_error("not applied: " + what);
    proto::sendEnvelope(router_, std::move(e), peer);
  };
  bool requesterAnswered = requester.empty();
  for (auto& [peer, e] : answers) {
    if (e.has_offer() || e.has_verdict() || e.has_revoked()) continue;
    if (e.has_reply()) {
      notApplied(peer, e.reply().job_id());
      requesterAnswered |= peer == requester;
      continue;
    }
    proto::sendEnvelope(router_, std::move(e), peer);
  }
  if (!requesterAnswered) notApplied(requester, 0);

  // Memory again as committed. Leases live on workers are forgotten: their results are
  // rejected and the tasks run again; new lease ids stay above every id handed out.
  const uint64_t nextLease = std::max(scheduler_.nextLeaseId(), store_->maxLeaseId() + 1);
  staleLeasesBelow_ = nextLease;
  book_.clear();
  scheduler_ = Scheduler(SchedulerSettings{settings_.retries, 3, nextLease});
  for (const auto& [peer, w] : workers_.all()) scheduler_.addWorker(peer, int(std::max(1u, w.hello.slots())));
  load();
  // What the streams brought in this turn is not stored: it is stored again, in order, once
  // the job may go on. A stream whose job's creation was rolled back makes a new one (its id
  // may go to another job now), a heartbeat later rather than on every turn.
  streams_.rolledBack([this](JobId job) { return book_.job(job) != nullptr; },
                      steadySeconds() + std::chrono::duration<double>(proto::kHeartbeatInterval).count());

  // Every unfinished job needs the state database, so each pauses (one paused already says
  // why it cannot resume now). The pause is kept when
  // the database takes it, and in memory when not (a restart then resumes the jobs).
  try {
    store_->begin();
    for (auto& entry : book_.jobs()) pauseForStorage(entry.second, what);
    checkEpoch();
    store_->commit();
  } catch (const farm::StorageFault& e) {
    store_->rollback();
    log("the pauses are kept in memory only: " + std::string(e.what()));
  }
}

bool Coordinator::frameStorageFailed(JobEntry& job, FrameEntry& frame, size_t imageBytes, const std::string& error) {
  auto problem = farm::storageProblem(job.record.outDir.empty() ? "." : job.record.outDir, imageBytes);
  if (!problem) return false;
  pauseForStorage(job, "frame " + std::to_string(frame.record.number) + ": cannot write " + *problem + " (" + error + ")");
  return true;
}

void Coordinator::resumeAfterStorage(JobEntry& job) {
  clearStoragePause(job.record);
  for (auto& entry : job.frames) frameTaskDone(job, entry.second);
  updateJobState(job);
}

}  // namespace ribfarm::server
