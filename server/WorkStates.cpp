#include "server/WorkStates.h"

namespace ribfarm::server {
namespace {

template <class State, size_t N>
std::optional<State> parseAmong(const std::array<State, N>& states, std::string_view text) {
  for (State s : states)
    if (toText(s) == text) return s;
  return std::nullopt;
}

}  // namespace

const char* toText(JobState state) {
  switch (state) {
    case JobState::Queued: return "queued";
    case JobState::Running: return "running";
    case JobState::Paused: return "paused";
    case JobState::Done: return "done";
    case JobState::Failed: return "failed";
    case JobState::Cancelled: return "cancelled";
  }
  return "unknown";  // not reached: every value has its case
}

const char* toText(TaskState state) {
  switch (state) {
    case TaskState::Pending: return "pending";
    case TaskState::Done: return "done";
    case TaskState::Failed: return "failed";
    case TaskState::Cancelled: return "cancelled";
  }
  return "unknown";  // not reached: every value has its case
}

const char* toText(AttemptOutcome outcome) {
  switch (outcome) {
    case AttemptOutcome::Running: return "running";
    case AttemptOutcome::Done: return "done";
    case AttemptOutcome::Failed: return "failed";
    case AttemptOutcome::Lost: return "lost";
    case AttemptOutcome::Superseded: return "superseded";
    case AttemptOutcome::Cancelled: return "cancelled";
  }
  return "unknown";  // not reached: every value has its case
}

std::optional<JobState> parseJobState(std::string_view text) { return parseAmong(kJobStates, text); }
std::optional<TaskState> parseTaskState(std::string_view text) { return parseAmong(kTaskStates, text); }
std::optional<AttemptOutcome> parseAttemptOutcome(std::string_view text) { return parseAmong(kAttemptOutcomes, text); }

bool finished(JobState state) {
  return state == JobState::Done || state == JobState::Failed || state == JobState::Cancelled;
}

}  // namespace ribfarm::server
