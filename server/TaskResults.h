#pragma once
// What a worker's result of a task comes to, without sockets or clocks: the result is
// presented to the scheduler as the lease it names (lease id, fencing token, secret, the
// sender), its tile checked against the window that lease was for only while the lease is
// live, and the memory the worker measured against the limit; the scheduler's verdict and
// the attempt's error follow, with the answer the worker is sent. What then happens to the
// task (its tile stored, its frame written, its failure recorded) is the coordinator's.
#include <cstdint>
#include <string>

#include "proto/ribfarm.pb.h"
#include "server/JobBook.h"
#include "server/JobLimits.h"
#include "server/Scheduler.h"

namespace ribfarm::server {

struct ResultJudgement {
  Verdict verdict;
  std::string error;  // why the attempt failed (the worker's, its tile's, a limit's); "" when accepted
  ribfarm::v1::TaskVerdict answer;  // what the worker is told
};

// `dropped`: the result was too large to read (`result` holds its small fields); the attempt
// fails for that reason. `workerName` names the sender in a limit's error. Completes the
// lease in `scheduler`.
ResultJudgement judgeResult(Scheduler& scheduler, const JobBook& book, const WorkerId& peer,
                            const ribfarm::v1::TaskResult& result, const std::string& dropped, const JobLimits& limits,
                            const std::string& workerName, double now);

// The pixels of the window of the task `result` is for, when `peer` holds a lease of it;
// else 0 (the size a result may have follows from it).
uint64_t leasedPixels(const Scheduler& scheduler, const JobBook& book, const WorkerId& peer,
                      const ribfarm::v1::TaskResult& result);
// Why `tile` is not the window `task` was leased for (its frame's size, its crop), or "".
std::string tileWindowError(const ribfarm::v1::Tile& tile, const TaskRecord& task, const JobBook& book);

}  // namespace ribfarm::server
