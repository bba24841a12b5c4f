// A failed frame of an unfinished job renders again (the web monitor's "retry"): its tasks
// that have no tile go back to the scheduler with their retries renewed, the tiles that
// arrived are kept, and the job's error goes when it was this frame's and no other frame
// failed. A frame that reads earlier frames' files is retried once those are written, and a
// job with a video is not retried frame by frame (its video has passed the frame already).
#include <algorithm>
#include <filesystem>

#include "server/Coordinator.h"
#include "server/JobControls.h"

namespace ribfarm::server {
namespace fs = std::filesystem;
namespace v1 = ribfarm::v1;

std::string Coordinator::retryFrame(JobEntry& job, const v1::JobControl& c) {
  auto found = job.frames.find(c.frame());
  std::optional<FrameState> state;
  if (found != job.frames.end()) state = found->second.record.state;
  if (std::string refused = retryRefusal(c, state); !refused.empty()) return refused;
  const std::string what = "job " + std::to_string(job.record.id) + " frame " + std::to_string(c.frame());
  if (!job.record.video.empty()) return what + ": the job writes a video, whose frames are not retried one by one";
  FrameEntry& frame = found->second;
  if (!missingInputs(frame).empty()) return what + " reads files of frames not written: retry those first";
  frame.record.state = FrameState::Pending;
  frame.record.written.clear();
  store_->updateFrame(frame.record);
  for (TaskId id : frame.tasks) {
    TaskRecord& task = book_.task(id)->record;
    if (task.state == TaskState::Done && fs::exists(task.tile)) continue;
    task.state = TaskState::Pending;
    task.tile.clear();
    store_->updateTask(task);
    scheduler_.retryTask(id, job.record.id, task.attempts);
  }
  const bool otherFailed = std::any_of(job.frames.begin(), job.frames.end(), [](const auto& f) {
    return f.second.record.state == FrameState::Failed;
  });
  if (!otherFailed && job.record.error.rfind("video: ", 0) != 0) job.record.error.clear();
  log(what + " retried");
  return {};
}

}  // namespace ribfarm::server
