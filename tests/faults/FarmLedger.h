#pragma once
// What a run did, counted from the coordinators' own records: their state database (tasks and
// every attempt with its outcome) and its log (each frame written). A duplicate completion
// is a task with two attempts accepted as done, or a frame written twice.
#include <cstdint>
#include <set>
#include <string>

namespace ribfarm::faults {

struct FarmLedger {
  int tasks = 0;
  int tasksDone = 0;
  int attempts = 0;
  int attemptsRedone = 0;     // attempts that did not end done (lost, superseded, failed): work redone
  int tasksRerun = 0;         // tasks with more than one attempt
  int duplicateCompletions = 0;
  int resultsRejected = 0;    // late results the coordinator refused (log)
};

// Reads the ledger of job `job` (0: every job) from the coordinators' state (`state`: a state
// directory, whose SQLite file is read, or a postgresql:// URI) and their log text.
// Throws std::runtime_error when the database cannot be read.
FarmLedger readLedger(const std::string& state, uint64_t job, const std::string& coordinatorLog);
// The subset of `tasks` the state database records as done.
std::set<uint64_t> tasksDone(const std::string& state, const std::set<uint64_t>& tasks);

}  // namespace ribfarm::faults
