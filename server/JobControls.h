#pragma once
// `ribfarm cancel`, `pause` and `resume`, without sockets or clocks: why a request is
// refused before anything is done to its job (no action: 0, what an unset field reads as;
// an action this coordinator does not know; no such job; a job that has ended).
#include <optional>
#include <string>

#include "proto/ribfarm.pb.h"
#include "server/WorkStates.h"

namespace ribfarm::server {

// Why `request` is refused, or "" to apply it. `state`: its job's, nullopt when there is none.
std::string controlRefusal(const ribfarm::v1::JobControl& request, std::optional<JobState> state);

}  // namespace ribfarm::server
