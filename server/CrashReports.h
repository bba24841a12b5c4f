#pragma once
// A worker's report, in the hello of its next process, that a fatal signal ended the one
// before while it rendered a lease, without sockets or clocks. When the coordinator had
// already given up on that session (it stopped answering), the report comes after its lease
// was lost: the leases of such sessions are kept (the most recent kKept) so that the lost
// attempt's error, and its job's when that error became the job's, can say the signal.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "proto/ribfarm.pb.h"
#include "server/Scheduler.h"

namespace ribfarm::server {

// "task killed its worker (signal N, SIGNAME)".
std::string killedWorkerText(int signal);

struct LostLease {
  std::string secret;
  TaskId task = 0;
  JobId job = 0;
  std::string name, error;  // "worker HOST (ID)", what its attempt says
};

class LostLeases {
 public:
  static constexpr size_t kKept = 4096;

  // The lease `leaseId` of a session given up on; the oldest go past kKept.
  void add(uint64_t leaseId, LostLease lease);
  // The lost lease `crash` names with its secret and task, taken out; nullopt for any other.
  std::optional<LostLease> claim(const ribfarm::v1::TaskCrash& crash);
  size_t size() const { return leases_.size(); }

 private:
  std::map<uint64_t, LostLease> leases_;
};

// `jobError` with its ending ": WAS" made ": NOW"; nullopt when it does not end with `was`.
std::optional<std::string> rewrittenJobError(const std::string& jobError, const std::string& was, const std::string& now);

}  // namespace ribfarm::server
