// Finished jobs leave the coordinator's memory: a farm that runs jobs
// for months keeps only the unfinished ones, whose tasks it schedules; a done, failed or
// cancelled job's frames, tasks and attempts stay in SQLite, and `status`, `logs` and `fetch`
// read them back from there when asked. A job leaves once its end is committed (a failed
// turn reloads memory from the database anyway) and once no RIB stream still feeds it.
#include <algorithm>

#include "Coordinator.h"

namespace ribfarm::server {
namespace v1 = ribfarm::v1;

void Coordinator::readStoredJob(Job& job, std::map<TaskId, Task>& tasks) {
  const JobId id = job.record.id;
  for (FrameRecord& r : store_->frames(id)) job.frames[r.number].record = std::move(r);
  for (TaskRecord& r : store_->tasks(id)) {
    auto frame = job.frames.find(r.frame);
    if (frame == job.frames.end()) continue;
    frame->second.tasks.push_back(r.id);
    tasks[r.id].record = std::move(r);
  }
  for (const AttemptRecord& a : store_->attempts(id))
    if (!a.error.empty())
      if (auto t = tasks.find(a.task); t != tasks.end()) t->second.errors.push_back(a.worker + ": " + a.error);
}

std::optional<Coordinator::StoredJob> Coordinator::storedJob(JobId id) {
  auto record = store_->job(id);
  if (!record) return std::nullopt;
  StoredJob stored;
  stored.job.record = std::move(*record);
  readStoredJob(stored.job, stored.tasks);
  return stored;
}

void Coordinator::forgetFinishedJobs() {
  std::set<std::string> unused;
  for (auto job = jobs_.begin(); job != jobs_.end();) {
    const bool streamed = std::any_of(streams_.begin(), streams_.end(), [&](const auto& s) { return s.second.job == job->first; });
    if (!job->second.record.finished() || streamed) {
      ++job;
      continue;
    }
    for (const auto& [number, frame] : job->second.frames) {
      for (TaskId id : frame.tasks) tasks_.erase(id);
      unused.insert(frame.offer.rib().hash());
      for (const v1::TaskFile& f : frame.offer.files()) unused.insert(f.hash());
    }
    job = jobs_.erase(job);
  }
  collectBlobs(unused);
}

void Coordinator::collectBlobs(std::set<std::string> candidates) {
  // A finished job's end is committed before it leaves memory, and a restart loads only
  // unfinished jobs: what none of them names is never read again.
  for (const auto& [id, job] : jobs_)
    for (const auto& [number, frame] : job.frames) {
      candidates.erase(frame.offer.rib().hash());
      for (const v1::TaskFile& f : frame.offer.files()) candidates.erase(f.hash());
    }
  for (const std::string& hash : candidates) {
    blobs_->erase(hash);
    store_->removeBlob(hash);
  }
}

v1::Envelope Coordinator::jobsStatus(JobId only) {
  v1::Envelope out;
  v1::JobList* list = out.mutable_jobs();  // an empty list is still an answer
  if (only) {
    if (const Job* job = jobOf(only))
      *list->add_jobs() = status(*job, tasks_, true);
    else if (auto stored = storedJob(only))
      *list->add_jobs() = status(stored->job, stored->tasks, true);
    return out;
  }
  // Every job in id order: unfinished ones from memory, finished ones summed up by SQLite.
  const std::map<JobId, JobCounts> counts = store_->jobCounts();
  for (const JobRecord& record : store_->jobs()) {
    if (const Job* job = jobOf(record.id)) {
      *list->add_jobs() = status(*job, tasks_, false);
      continue;
    }
    v1::JobStatus s = recordStatus(record);
    if (auto c = counts.find(record.id); c != counts.end()) {
      s.set_frames_total(c->second.frames);
      s.set_frames_done(c->second.framesDone);
      s.set_frames_failed(c->second.framesFailed);
      s.set_tasks_total(c->second.tasks);
      s.set_tasks_done(c->second.tasksDone);
    }
    *list->add_jobs() = std::move(s);
  }
  return out;
}

}  // namespace ribfarm::server
