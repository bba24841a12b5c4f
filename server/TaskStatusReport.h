#pragma once
// A frame's tasks as the web monitor shows them (its bucket map and attempts), from the book,
// the scheduler's leases and the worker sessions, without sockets or clocks: each task's
// bucket, its state ("running" while a lease of it is live), its attempts and their errors,
// and the workers rendering it now.
#include "proto/ribfarm.pb.h"
#include "server/JobBook.h"
#include "server/Scheduler.h"
#include "server/WorkerSessions.h"

namespace ribfarm::server {

void addTaskStatuses(const FrameEntry& frame, const JobBook& book, const Scheduler& scheduler,
                     const WorkerSessions& workers, ribfarm::v1::FrameStatus& out);

}  // namespace ribfarm::server
