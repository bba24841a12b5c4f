#pragma once
// The web monitor's JSON (docs/api.md), made from the protocol's answers without sockets:
// a job as the job list shows it (with its progress and ETA), a job with its frames, their
// tasks and attempts, its log, a worker; and an action's request read from its URL and body.
// Every text is passed on as given (JSON escapes it); the page escapes what it shows.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>

#include "proto/ribfarm.pb.h"

namespace ribfarm::web {

// Seconds left at the pace so far (its tasks done against its running time), or -1 when that
// says nothing: no task done yet, the job ended, paused, or its frames still arriving.
double etaSeconds(const ribfarm::v1::JobStatus& job);

nlohmann::json jobJson(const ribfarm::v1::JobStatus& job);
// jobJson with "frames": each with its files, errors and (when asked for) tasks.
nlohmann::json jobDetailJson(const ribfarm::v1::JobStatus& job);
// The job's log: its intake diagnostics, then each frame's attempt errors, "frame N: text".
nlohmann::json jobLogJson(const ribfarm::v1::JobStatus& job);
nlohmann::json workerJson(const ribfarm::v1::WorkerInfo& worker);

// POST /api/v1/jobs/ID/ACTION with `body` (JSON, "" for none): the request, or why it is
// not one. Actions: pause, resume, cancel, retry ({"frame": N}), priority ({"priority": N}).
std::variant<ribfarm::v1::JobControl, std::string> parseAction(uint64_t job, const std::string& action,
                                                               const std::string& body);

}  // namespace ribfarm::web
