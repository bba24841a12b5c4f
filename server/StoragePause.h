#pragma once
// A job waiting for storage (a full disk, a read-only one, a failing state database): it is
// paused as a job the user paused is, and its record's `storagePause` says what failed and
// what to do; clients read that as the job's error until `ribfarm resume`. The pause is kept
// apart from the job's error, so a task that fails meanwhile still says why the job failed.
#include <string>

#include "server/StateStore.h"

namespace ribfarm::server {

// Pauses an unfinished job for `what` (the file, the system's reason). The first cause stays:
// tasks still running when the job paused fail the same way.
void pauseForStorage(JobRecord& job, const std::string& what);
bool pausedForStorage(const JobRecord& job);
// Nothing waits for space any more (resumed, ended).
void clearStoragePause(JobRecord& job);
// What clients read as the job's error: the pause while there is one.
const std::string& shownError(const JobRecord& job);

}  // namespace ribfarm::server
