#pragma once
// Follows a job until it ends: a progress line per job on a terminal (frames, tasks, running
// tasks, elapsed time and the time left), a line per finished frame otherwise, then each
// frame's files and errors.
#include <atomic>
#include <cstdint>
#include <optional>

#include "FarmClient.h"

namespace ribfarm::client {

// The job's final status; nullopt when the coordinator stopped answering or `stop` (when
// given) became true.
std::optional<ribfarm::v1::JobStatus> watchJob(FarmClient& client, uint64_t job, bool quiet,
                                               const std::atomic<bool>* stop = nullptr);

// One job as text: its state, counts, error and, when known, its frames.
void printJob(const ribfarm::v1::JobStatus& job, bool frames);

}  // namespace ribfarm::client
