#pragma once
// The coordinator's and a worker's command lines, built here only, so flags every fault run
// needs (keys, limits) are added in one place. RIBFARM_FAULTS_COORDINATOR_ARGS and
// RIBFARM_FAULTS_WORKER_ARGS (space-separated) append flags without rebuilding.
#include <string>
#include <vector>

#include "proto/CurveKeys.h"

namespace ribfarm::faults {

// The farm's CURVE keys, made fresh in a directory: the coordinator's pair, one pair the
// workers share and one for clients, whose public keys are the coordinator's authorised ones.
// The namespaces' addresses are not loopback, so the farm talks CURVE, as a farm across hosts
// does: the faults are tested with the encryption and authentication a studio runs.
class FarmKeys {
 public:
  explicit FarmKeys(std::string dir);  // throws std::runtime_error when the keys cannot be made
  std::string coordinatorSecret() const { return dir_ + "/coordinator.key"; }
  std::string coordinatorPublic() const { return dir_ + "/coordinator.pub"; }
  std::string authorized() const { return dir_ + "/authorized"; }
  std::string workerSecret() const { return dir_ + "/worker.key"; }
  // What a client in the test's namespace talks CURVE with.
  const proto::CurveClientKeys& client() const { return client_; }

 private:
  std::string dir_;
  proto::CurveClientKeys client_;
};

// With `database` (a postgresql:// URI): the state there, its files in `stateDir`, and
// `advertise` the endpoint the standbys point workers and clients to while it leads.
std::vector<std::string> coordinatorCommand(const std::string& listen, const std::string& stateDir, const FarmKeys& keys,
                                            const std::string& database = {}, const std::string& advertise = {});
std::vector<std::string> workerCommand(const std::string& coordinator, const std::string& cacheDir, int threads,
                                       int slots, const FarmKeys& keys);

}  // namespace ribfarm::faults
