#include "server/TaskStatusReport.h"

#include <algorithm>

#include "proto/Wire.h"

namespace ribfarm::server {
namespace v1 = ribfarm::v1;

void addTaskStatuses(const FrameEntry& frame, const JobBook& book, const Scheduler& scheduler,
                     const WorkerSessions& workers, v1::FrameStatus& out) {
  for (TaskId id : frame.tasks) {
    const TaskEntry& task = book.task(id);
    v1::TaskStatus* s = out.add_task_list();
    s->set_task_id(id);
    const std::vector<Lease> live = scheduler.liveLeases(id);
    // A written frame's tasks are done whatever their own rows say (their tiles are gone).
    const bool done = task.record.state == TaskState::Done || frame.record.state == FrameState::Done;
    s->set_state(done ? "done" : task.record.state == TaskState::Pending && !live.empty() ? "running"
                                                                                         : toText(task.record.state));
    s->mutable_crop()->set_xmin(task.record.crop[0]);
    s->mutable_crop()->set_xmax(task.record.crop[1]);
    s->mutable_crop()->set_ymin(task.record.crop[2]);
    s->mutable_crop()->set_ymax(task.record.crop[3]);
    s->set_attempts(std::max<uint64_t>(task.record.attempts, scheduler.attempts(id)));
    for (const Lease& l : live) s->add_workers(workers.name(l.worker));
    for (const std::string& e : task.errors) s->add_errors(proto::utf8Text(e));
  }
}

}  // namespace ribfarm::server
