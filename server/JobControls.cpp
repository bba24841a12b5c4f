#include "server/JobControls.h"

namespace ribfarm::server {
namespace v1 = ribfarm::v1;

std::string controlRefusal(const v1::JobControl& request, std::optional<JobState> state) {
  const std::string job = "job " + std::to_string(request.job_id());
  if (request.action() == v1::JobControl::ACTION_UNSPECIFIED)
    return job + ": the request names no action (cancel, pause, resume, retry a frame, set the priority)";
  if (!v1::JobControl::Action_IsValid(request.action())) return job + ": unknown action " + std::to_string(int(request.action()));
  if (!state) return "no " + job;
  if (finished(*state)) return job + " is already " + toText(*state);
  return {};
}

std::string retryRefusal(const v1::JobControl& request, std::optional<FrameState> frame) {
  const std::string what = "job " + std::to_string(request.job_id()) + " frame " + std::to_string(request.frame());
  if (!frame) return "job " + std::to_string(request.job_id()) + " has no frame " + std::to_string(request.frame());
  if (*frame != FrameState::Failed) return what + " is " + toText(*frame) + ": only a failed frame is retried";
  return {};
}

}  // namespace ribfarm::server
