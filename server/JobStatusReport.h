#pragma once
// What `ribfarm status` says of a job, from its records, the book and the scheduler's leases,
// without sockets or clocks: the job's state and error as clients read them, its frames and
// tasks counted, and per frame its files and the attempts' errors, each line once a frame.
// Time comes in as seconds since the epoch, for the job's running time.
#include "proto/ribfarm.pb.h"
#include "server/JobBook.h"
#include "server/Scheduler.h"
#include "server/StateStore.h"

namespace ribfarm::server {

// What the job's record alone says (a finished job's counts come from elsewhere).
ribfarm::v1::JobStatus recordStatus(const JobRecord& record, double now);
// The job as `book` holds it, with a line per frame when `withFrames`; a task runs while
// `scheduler` has a live lease of it.
ribfarm::v1::JobStatus jobStatus(const JobEntry& job, const JobBook& book, const Scheduler& scheduler, bool withFrames,
                                 double now);

}  // namespace ribfarm::server
