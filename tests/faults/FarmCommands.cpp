#include "FarmCommands.h"

#include <cstdlib>
#include <sstream>

namespace ribfarm::faults {

namespace {

void appendFromEnvironment(std::vector<std::string>& args, const char* variable) {
  const char* extra = std::getenv(variable);
  if (!extra) return;
  std::istringstream words(extra);
  std::string word;
  while (words >> word) args.push_back(word);
}

}  // namespace

std::vector<std::string> coordinatorCommand(const std::string& listen, const std::string& stateDir) {
  std::vector<std::string> args{RIBFARM_COORDINATOR_BIN, "--listen", listen, "--state", stateDir};
  appendFromEnvironment(args, "RIBFARM_FAULTS_COORDINATOR_ARGS");
  return args;
}

std::vector<std::string> workerCommand(const std::string& coordinator, const std::string& cacheDir, int threads,
                                       int slots) {
  std::vector<std::string> args{RIBFARM_WORKER_BIN, "--coordinator", coordinator, "--cache", cacheDir,
                                "--threads", std::to_string(threads), "--slots", std::to_string(slots)};
  appendFromEnvironment(args, "RIBFARM_FAULTS_WORKER_ARGS");
  return args;
}

}  // namespace ribfarm::faults
