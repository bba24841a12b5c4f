#include "tests/faults/FarmCommands.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace ribfarm::faults {

namespace {

void appendFromEnvironment(std::vector<std::string>& args, const char* variable) {
  const char* extra = std::getenv(variable);
  if (!extra) return;
  std::istringstream words(extra);
  std::string word;
  while (words >> word) args.push_back(word);
}

// NAME.key and NAME.pub in `dir`, the public one also in `authorized` when given.
proto::CurveKeyPair writePair(const std::string& dir, const std::string& name, const std::string& authorized = {}) {
  const proto::CurveKeyPair pair = proto::generateCurveKeyPair();
  if (std::string error = proto::writeCurveKeyPair(dir + "/" + name, pair); !error.empty())
    throw std::runtime_error("fault farm keys: " + error);
  if (!authorized.empty())
    std::filesystem::copy_file(dir + "/" + name + ".pub", authorized + "/" + name + ".pub");
  return pair;
}

}  // namespace

FarmKeys::FarmKeys(std::string dir) : dir_(std::move(dir)) {
  std::filesystem::create_directories(authorized());
  client_.serverPublicKey = writePair(dir_, "coordinator").publicKey;
  writePair(dir_, "worker", authorized());
  client_.own = writePair(dir_, "client", authorized());
}

std::vector<std::string> coordinatorCommand(const std::string& listen, const std::string& stateDir, const FarmKeys& keys,
                                            const std::string& database, const std::string& advertise) {
  std::vector<std::string> args{RIBFARM_COORDINATOR_BIN, "--listen", listen, "--curve-key", keys.coordinatorSecret(),
                                "--authorized-keys", keys.authorized()};
  if (database.empty()) args.insert(args.end(), {"--state", stateDir});
  else args.insert(args.end(), {"--state", database, "--state-files", stateDir, "--advertise", advertise});
  // Jobs write beside the state, in the farm's scratch directory.
  args.insert(args.end(), {"--output-root", std::filesystem::path(stateDir).parent_path().string()});
  appendFromEnvironment(args, "RIBFARM_FAULTS_COORDINATOR_ARGS");
  return args;
}

std::vector<std::string> workerCommand(const std::string& coordinator, const std::string& cacheDir, int threads,
                                       int slots, const FarmKeys& keys) {
  std::vector<std::string> args{RIBFARM_WORKER_BIN, "--coordinator", coordinator, "--cache", cacheDir,
                                "--threads", std::to_string(threads), "--slots", std::to_string(slots),
                                "--coordinator-key", keys.coordinatorPublic(), "--key", keys.workerSecret()};
  appendFromEnvironment(args, "RIBFARM_FAULTS_WORKER_ARGS");
  return args;
}

}  // namespace ribfarm::faults
