// Finished jobs leave the coordinator's memory: a farm that runs jobs
// for months keeps only the unfinished ones, whose tasks it schedules; a done, failed or
// cancelled job's frames, tasks and attempts stay in SQLite, and `status`, `logs` and `fetch`
// read them back from there when asked. A job leaves once its end is committed (a failed
// turn reloads memory from the database anyway) and once no RIB stream still feeds it.
#include "server/Coordinator.h"
#include "server/JobStatusReport.h"
#include "server/TaskStatusReport.h"

namespace ribfarm::server {
namespace v1 = ribfarm::v1;

JobEntry& Coordinator::readStoredJob(JobRecord record, JobBook& book) {
  const JobId id = record.id;
  JobEntry& job = book.add(std::move(record));
  for (FrameRecord& r : store_->frames(id)) {
    FrameEntry& frame = job.frames[r.number];
    frame.produced = parseInputs(r.inputs);
    frame.record = std::move(r);
  }
  for (TaskRecord& r : store_->tasks(id)) {
    auto frame = job.frames.find(r.frame);
    if (frame == job.frames.end()) continue;
    frame->second.tasks.push_back(r.id);
    book.addTask(std::move(r));
  }
  for (const AttemptRecord& a : store_->attempts(id))
    if (!a.error.empty())
      if (TaskEntry* t = book.task(a.task)) t->errors.push_back(a.worker + ": " + a.error);
  return job;
}

std::optional<JobBook> Coordinator::storedJob(JobId id) {
  auto record = store_->job(id);
  if (!record) return std::nullopt;
  std::optional<JobBook> stored(std::in_place);
  readStoredJob(std::move(*record), *stored);
  return stored;
}

void Coordinator::forgetFinishedJobs() {
  std::set<std::string> unused;
  std::vector<JobId> finished;
  for (const auto& entry : book_.jobs()) {
    const JobId id = entry.first;
    if (!entry.second.record.finished() || streams_.feeds(id)) continue;
    finished.push_back(id);
    for (const auto& [number, frame] : entry.second.frames) {
      unused.insert(frame.offer.rib().hash());
      for (const v1::TaskFile& f : frame.offer.files()) unused.insert(f.hash());
    }
  }
  for (JobId id : finished) book_.forget(id);
  collectBlobs(unused);
}

void Coordinator::collectBlobs(std::set<std::string> candidates) {
  // A finished job's end is committed before it leaves memory, and a restart loads only
  // unfinished jobs: what none of them names is never read again.
  for (const auto& [id, job] : book_.jobs())
    for (const auto& [number, frame] : job.frames) {
      candidates.erase(frame.offer.rib().hash());
      for (const v1::TaskFile& f : frame.offer.files()) candidates.erase(f.hash());
    }
  for (const std::string& hash : candidates) {
    blobs_->erase(hash);
    store_->removeBlob(hash);
  }
}

v1::Envelope Coordinator::jobsStatus(JobId only, bool tasks) {
  v1::Envelope out;
  v1::JobList* list = out.mutable_jobs();  // an empty list is still an answer
  if (only) {
    std::optional<JobBook> stored;
    const JobBook* book = book_.job(only) ? &book_ : (stored = storedJob(only)) ? &*stored : nullptr;
    if (!book) return out;
    const JobEntry& job = *book->job(only);
    v1::JobStatus* s = list->add_jobs();
    *s = jobStatus(job, *book, scheduler_, true, epochSeconds());
    if (tasks)
      for (v1::FrameStatus& frame : *s->mutable_frames())
        addTaskStatuses(job.frames.at(frame.number()), *book, scheduler_, workers_, frame);
    return out;
  }
  // Every job in id order: unfinished ones from memory, finished ones summed up by SQLite.
  const std::map<JobId, JobCounts> counts = store_->jobCounts();
  for (const JobRecord& record : store_->jobs()) {
    if (const JobEntry* job = book_.job(record.id)) {
      *list->add_jobs() = jobStatus(*job, book_, scheduler_, false, epochSeconds());
      continue;
    }
    v1::JobStatus s = recordStatus(record, epochSeconds());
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
