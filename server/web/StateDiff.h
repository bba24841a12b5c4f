#pragma once
// What changed between two samples of the coordinator, as the web monitor's events, without
// sockets or clocks: a job whose state, progress, priority or error changed ("job", its
// jobJson), a frame whose state or tasks done changed ("frame"), a task (a bucket) whose state
// changed ("tile"), and the workers when anything but their idle time changed ("workers").
// The first sample only sets what later ones are compared with: the page reads the state as
// it stands from the API, then follows the events.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "proto/ribfarm.pb.h"

namespace ribfarm::web {

struct Change {
  std::string type;
  nlohmann::json data;
};

class StateDiff {
 public:
  // The job list (without frames). `changedJobs` gets the jobs that changed.
  std::vector<Change> jobs(const ribfarm::v1::JobList& list, std::vector<uint64_t>& changedJobs);
  // One job with its frames and their tasks (JobRef.tasks).
  std::vector<Change> job(const ribfarm::v1::JobStatus& detail);
  std::vector<Change> workers(const ribfarm::v1::WorkerList& list);
  // A finished job's frames and tasks will not change again: they are no longer kept.
  void forget(uint64_t job) {
    frames_.erase(job);
    tasks_.erase(job);
  }
  // Ends the first sample: from now on differences are events.
  void sampled() { first_ = false; }
  bool first() const { return first_; }

 private:
  bool first_ = true;
  std::map<uint64_t, std::string> jobs_;  // what a job event compares, as text
  std::map<uint64_t, std::map<int, std::string>> frames_;  // by job
  std::map<uint64_t, std::map<uint64_t, std::string>> tasks_;  // by job
  std::string workers_;
};

}  // namespace ribfarm::web
