#include "server/StoragePause.h"

namespace ribfarm::server {
namespace {

// What the user can do about `what`, from the system's reason in it.
std::string storageAdvice(const std::string& what) {
  for (const char* full : {"No space left on device", "Disk quota exceeded", "database or disk is full"})
    if (what.find(full) != std::string::npos) return "free space";
  for (const char* locked : {"Read-only file system", "Permission denied", "Operation not permitted"})
    if (what.find(locked) != std::string::npos) return "make it writable";
  return "fix it";
}

}  // namespace

void pauseForStorage(JobRecord& job, const std::string& what) {
  if (job.finished()) return;
  job.state = JobState::Paused;
  if (job.storagePause.empty())
    job.storagePause = "paused: " + what + "; " + storageAdvice(what) + ", then: ribfarm resume " + std::to_string(job.id);
}

bool pausedForStorage(const JobRecord& job) { return !job.storagePause.empty(); }

void clearStoragePause(JobRecord& job) { job.storagePause.clear(); }

const std::string& shownError(const JobRecord& job) { return job.storagePause.empty() ? job.error : job.storagePause; }

}  // namespace ribfarm::server
