#pragma once
// The coordinator's and a worker's command lines, built here only, so flags every fault run
// needs (keys, limits) are added in one place. RIBFARM_FAULTS_COORDINATOR_ARGS and
// RIBFARM_FAULTS_WORKER_ARGS (space-separated) append flags without rebuilding.
#include <string>
#include <vector>

namespace ribfarm::faults {

std::vector<std::string> coordinatorCommand(const std::string& listen, const std::string& stateDir);
std::vector<std::string> workerCommand(const std::string& coordinator, const std::string& cacheDir, int threads,
                                       int slots);

}  // namespace ribfarm::faults
