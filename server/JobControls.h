#pragma once
// `ribfarm cancel`, `pause` and `resume`, and the web monitor's frame retry and priority
// change, without sockets or clocks: why a request is refused before anything is done to its
// job (no action: 0, what an unset field reads as; an action this coordinator does not know;
// no such job; a job that has ended; a retry of a frame that is not there or has not failed).
#include <optional>
#include <string>

#include "proto/ribfarm.pb.h"
#include "server/WorkStates.h"

namespace ribfarm::server {

// Why `request` is refused, or "" to apply it. `state`: its job's, nullopt when there is none.
std::string controlRefusal(const ribfarm::v1::JobControl& request, std::optional<JobState> state);
// Why RETRY_FRAME of `request.frame()` is refused, or "". `frame`: its state, nullopt when the
// job has no such frame.
std::string retryRefusal(const ribfarm::v1::JobControl& request, std::optional<FrameState> frame);

}  // namespace ribfarm::server
