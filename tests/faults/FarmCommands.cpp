#include "tests/faults/FarmCommands.h"

#include <cstdlib>
#include <filesystem>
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
  // The namespaces' addresses are not loopback, so the coordinator would insist on CURVE: the
  // faults under test are the network's and the processes', and CURVE is tested on its own
  // (tests/security), so these runs go plain.
  std::vector<std::string> args{RIBFARM_COORDINATOR_BIN, "--listen", listen, "--state", stateDir, "--allow-plain"};
  // Jobs write beside the state, in the farm's scratch directory.
  args.insert(args.end(), {"--output-root", std::filesystem::path(stateDir).parent_path().string()});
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
