#pragma once
// The states of a job, its frames and their tasks, and what became of each attempt of a task.
// The coordinator compares these; their texts are for the edges only: the state database
// (whose CHECKs list them), the messages clients read, and the log. The texts are those the
// database held before, so old rows read.
#include <array>
#include <optional>
#include <string_view>

namespace ribfarm::server {

enum class JobState { Queued, Running, Paused, Done, Failed, Cancelled };

// A frame and its tasks go through the same states: pending, then done, failed, or
// cancelled when their job ended first.
enum class TaskState { Pending, Done, Failed, Cancelled };
using FrameState = TaskState;

// One lease of a task: running until its result (done; failed, also past its time), its loss
// (its worker gone, its tile not stored), the task's other lease finishing first, or its
// job's end.
enum class AttemptOutcome { Running, Done, Failed, Lost, Superseded, Cancelled };

// Every value, for the parsers and the database's CHECK.
inline constexpr std::array kJobStates{JobState::Queued, JobState::Running, JobState::Paused,
                                       JobState::Done,   JobState::Failed,  JobState::Cancelled};
inline constexpr std::array kTaskStates{TaskState::Pending, TaskState::Done, TaskState::Failed, TaskState::Cancelled};
inline constexpr std::array kAttemptOutcomes{AttemptOutcome::Running, AttemptOutcome::Done,
                                             AttemptOutcome::Failed,  AttemptOutcome::Lost,
                                             AttemptOutcome::Superseded, AttemptOutcome::Cancelled};

// The state's text, a literal.
const char* toText(JobState state);
const char* toText(TaskState state);
const char* toText(AttemptOutcome outcome);
// The state a text names; nullopt for any other text.
std::optional<JobState> parseJobState(std::string_view text);
std::optional<TaskState> parseTaskState(std::string_view text);
std::optional<AttemptOutcome> parseAttemptOutcome(std::string_view text);

// Done, failed or cancelled: nothing more happens to the job.
bool finished(JobState state);

}  // namespace ribfarm::server
