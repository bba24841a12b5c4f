// The farm's programs (ribfarm, ribfarm-coordinator, ribfarm-worker) as a user runs them:
// endpoints and options as the README writes them, bad usage refused with a message naming
// the option and exit code 2, never a crash.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <zmq.hpp>

#include "farm/BlobHash.h"
#include "proto/CurveKeys.h"
#include "tests/support/farm/FarmHarness.h"
#include "tests/support/ShellCommand.h"

using namespace ribfarm::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

// A TCP port on loopback that nothing listens on now.
int freeTcpPort() {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof address;
  bind(fd, reinterpret_cast<sockaddr*>(&address), size);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  close(fd);
  return ntohs(address.sin_port);
}

const std::string kEndpointForms = "is not an endpoint: give tcp://HOST:PORT (or HOST:PORT), ipc://PATH or inproc://NAME";

TEST(CommandLine, EndpointsWithoutASchemeAreTcp) {
  const std::string address = "127.0.0.1:" + std::to_string(freeTcpPort());
  FarmHarness farm(address);
  farm.startCoordinator();
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s)) << farm.coordinatorLog();
  const std::string log = farm.coordinatorLog();
  EXPECT_NE(log.find("listening on tcp://" + address), std::string::npos) << log;
  EXPECT_EQ(log.find("reachable from other hosts"), std::string::npos) << log;

  std::string output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", address, "status"}, output), 0) << output;
  // The ZeroMQ port is not the raw RIB port: said so, not a blank line.
  const std::string rib = farm.writeFile("anim.rib", animationRib(1, 32, 24, 1));
  EXPECT_EQ(runProgram({RIBFARM_BIN, "stream", rib, "--port", address.substr(address.find(':') + 1)}, output), 3) << output;
  EXPECT_NE(output.find("ribfarm: 127.0.0.1:" + address.substr(address.find(':') + 1) +
                        " gave no RIB port's answer: is it the coordinator's --rib-port?"),
            std::string::npos)
      << output;
  // Keys for a coordinator without CURVE: said, not waited on.
  ASSERT_EQ(runProgram({RIBFARM_BIN, "keygen", "-o", farm.dir() + "/artist"}, output), 0) << output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", address, "--coordinator-key", farm.dir() + "/artist.pub", "--key",
                        farm.dir() + "/artist.key", "status"},
                       output),
            5);
  EXPECT_NE(output.find("ribfarm: the coordinator at tcp://" + address +
                        " does not talk CURVE: leave out --coordinator-key and --key"),
            std::string::npos)
      << output;
  // The common options follow the subcommand as the README shows them.
  ASSERT_EQ(runProgram({RIBFARM_BIN, "workers", "--json", "-c", address}, output), 0) << output;
  EXPECT_NE(output.find("{\"workers\":[{"), std::string::npos) << output;
}

TEST(CommandLine, MalformedEndpointsAreBadUsageNamingTheOption) {
  std::string output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", "farmhost", "status"}, output), 2);
  EXPECT_NE(output.find("--coordinator: \"farmhost\" " + kEndpointForms), std::string::npos) << output;
  EXPECT_EQ(runProgram({RIBFARM_WORKER_BIN, "--coordinator", "tcp://farmhost"}, output), 2);
  EXPECT_NE(output.find("--coordinator: \"tcp://farmhost\" " + kEndpointForms), std::string::npos) << output;
  // In a list of coordinators, the one that is not an endpoint is named.
  EXPECT_EQ(runProgram({RIBFARM_WORKER_BIN, "--coordinator", "tcp://127.0.0.1:7370,farmhost"}, output), 2);
  EXPECT_NE(output.find("--coordinator: \"farmhost\" " + kEndpointForms), std::string::npos) << output;
  EXPECT_EQ(runProgram({RIBFARM_COORDINATOR_BIN, "--listen", "127.0.0.1:port", "--state", "/nonexistent"}, output), 2);
  EXPECT_NE(output.find("--listen: \"127.0.0.1:port\" " + kEndpointForms), std::string::npos) << output;
}

// The leader lease's times must keep leading inside the lease: renew < lead < expiry.
TEST(CommandLine, LeaseTimesOutOfOrderAreBadUsageSayingWhy) {
  std::string output;
  EXPECT_EQ(runProgram({RIBFARM_COORDINATOR_BIN, "--state", "/nonexistent", "--lease-lead-seconds", "5"}, output), 2);
  EXPECT_NE(output.find("--lease-lead-seconds (5) must be below --lease-expiry-seconds (5): the margin between them "
                        "keeps two coordinators from leading at once"),
            std::string::npos)
      << output;
  EXPECT_EQ(runProgram({RIBFARM_COORDINATOR_BIN, "--state", "/nonexistent", "--lease-renew-seconds", "3.5",
                        "--lease-expiry-seconds", "8"},
                       output),
            2);
  EXPECT_NE(output.find("--lease-renew-seconds (3.5) must be above 0 and below --lease-lead-seconds (3)"),
            std::string::npos)
      << output;
  EXPECT_EQ(runProgram({RIBFARM_COORDINATOR_BIN, "--state", "/nonexistent", "--lease-renew-seconds", "0"}, output), 2);
}

// Key files swapped for one another are named by the comment `ribfarm keygen` starts them
// with, not blamed on their mode.
TEST(CommandLine, SwappedKeyFilesAreRecognisedByTheirHeaders) {
  FarmHarness farm;
  std::string output;
  ASSERT_EQ(runProgram({RIBFARM_BIN, "keygen", "-o", farm.dir() + "/artist"}, output), 0) << output;
  const std::string pub = farm.dir() + "/artist.pub", key = farm.dir() + "/artist.key";
  EXPECT_EQ(runProgram({RIBFARM_BIN, "--coordinator-key", pub, "--key", pub, "status"}, output), 2);
  EXPECT_NE(output.find("ribfarm: " + pub + ": a public key file (its first line says so), where a secret key file "
                        "(NAME.key) belongs"),
            std::string::npos)
      << output;
  // Bounded: a worker that took the secret key for the coordinator's would try for ever.
  auto [status, text] = runShell("timeout 30 " RIBFARM_WORKER_BIN " --coordinator-key " + key + " --key " + key);
  EXPECT_EQ(status, 2) << text;
  EXPECT_NE(text.find("ribfarm-worker: " + key + ": a secret key file (its first line says so), where a public key "
                        "file (NAME.pub) belongs"),
            std::string::npos)
      << text;
}

TEST(CommandLine, CoordinatorSaysCurveIsOnAndHowManyKeysItAdmits) {
  FarmHarness farm;
  fs::create_directories(farm.dir() + "/authorized");
  std::string output;
  for (const std::string name : {"coordinator", "authorized/worker", "authorized/artist"})
    ASSERT_EQ(runProgram({RIBFARM_BIN, "keygen", "-o", farm.dir() + "/" + name}, output), 0) << output;
  farm.startCoordinator({"--curve-key", farm.dir() + "/coordinator.key", "--authorized-keys", farm.dir() + "/authorized"});
  EXPECT_TRUE(FarmHarness::waitFor(
      [&] { return farm.coordinatorLog().find("ribfarm-coordinator: CURVE on, 2 keys admitted\n") != std::string::npos; }, 30s))
      << farm.coordinatorLog();
}

// A client run with `args` (the ribfarm command line after the program): its exit status and
// what it printed.
struct ClientRun {
  int status;
  std::string output;
};
ClientRun runClient(const std::vector<std::string>& args) {
  std::vector<std::string> command{RIBFARM_BIN};
  command.insert(command.end(), args.begin(), args.end());
  ClientRun r{};
  r.status = runProgram(command, r.output);
  return r;
}

// Starts a worker on `farm` with `args` and waits (30 s at most) until it has logged `text`;
// its log so far.
std::string workerLogOnceItSays(FarmHarness& farm, const std::vector<std::string>& args, const std::string& text) {
  static int started = 0;
  const std::string log = farm.dir() + "/probe-worker-" + std::to_string(started++) + ".log";
  std::vector<std::string> command{RIBFARM_WORKER_BIN, "--cache", farm.dir() + "/cache"};
  command.insert(command.end(), args.begin(), args.end());
  const pid_t pid = startProcess(command, log);
  std::string said;
  FarmHarness::waitFor([&] { return (said = ribfarm::farm::readWholeFile(log).value_or("")).find(text) != std::string::npos; }, 30s);
  FarmHarness::killNow(pid);
  return said;
}

// Nothing listening is said as soon as connects have failed for a while (a coordinator just
// started gets that long), with exit code 3.
TEST(CommandLine, NothingListeningIsSaidWithTheSystemsReason) {
  const std::string nowhere = "127.0.0.1:" + std::to_string(freeTcpPort());
  ClientRun r = runClient({"-c", nowhere, "status"});
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("ribfarm: nothing listens at " + nowhere + " (Connection refused)"), std::string::npos) << r.output;
  FarmHarness scratch;
  const std::string said = "nothing listens at " + nowhere + " (Connection refused)";
  EXPECT_NE(workerLogOnceItSays(scratch, {"-c", nowhere}, said).find(said), std::string::npos);
}

// A coordinator that takes a request and never answers (hung) is the one case a client waits
// out its request's timeout for: here a ZeroMQ router on loopback that reads and stays silent.
TEST(CommandLine, SilentCoordinatorDoesNotAnswer) {
  zmq::context_t context;
  zmq::socket_t silent(context, zmq::socket_type::router);
  silent.set(zmq::sockopt::linger, 0);
  silent.bind("tcp://127.0.0.1:*");
  const std::string endpoint = silent.get(zmq::sockopt::last_endpoint);
  ribfarm::farmclient::FarmClient client(endpoint, 1s);
  EXPECT_FALSE(client.workers());
  EXPECT_EQ(client.failure().kind, ribfarm::proto::ConnectFailure::kNoAnswer);
  EXPECT_EQ(client.failure().message, "the coordinator at " + endpoint + " does not answer");
  // The request got there: the handshake worked, and only the answer is missing.
  zmq::message_t peer;
  EXPECT_TRUE(silent.recv(peer, zmq::recv_flags::dontwait));
}

// A coordinator on loopback TCP that talks CURVE alone and admits the key in authorized/
// (artist's), not stranger's. A client told why its keys do not do says so as soon as the
// handshake shows it, long before its request's 10 s are out (after them it would say "does
// not answer"), with exit 4 for refused keys and 5 for CURVE on one side only; a worker logs
// the same reason and tries again.
class CurveCoordinator : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(farm.dir() + "/authorized");
    std::string output;
    for (const std::string name : {"coordinator", "authorized/artist", "stranger"})
      ASSERT_EQ(runProgram({RIBFARM_BIN, "keygen", "-o", farm.dir() + "/" + name}, output), 0) << output;
    farm.startCoordinator({"--curve-key", farm.dir() + "/coordinator.key", "--authorized-keys", farm.dir() + "/authorized"});
    ASSERT_NE(farm.coordinatorLog().find("listening on"), std::string::npos) << farm.coordinatorLog();
  }
  std::string file(const std::string& name) const { return farm.dir() + "/" + name; }

  const std::string address = "127.0.0.1:" + std::to_string(freeTcpPort());
  const std::string at = "the coordinator at tcp://" + address;
  FarmHarness farm{address};
};

TEST_F(CurveCoordinator, KeylessClientIsToldToGiveKeys) {
  ClientRun r = runClient({"-c", address, "status"});
  EXPECT_EQ(r.status, 5) << r.output;
  EXPECT_NE(r.output.find("ribfarm: " + at +
                          " requires CURVE: give --coordinator-key (its public key, coordinator.pub) and --key (this "
                          "client's secret key, whose public key the coordinator admits)\n"),
            std::string::npos)
      << r.output;
}

TEST_F(CurveCoordinator, UnadmittedKeyIsNamedWithTheOptionThatAdmitsIt) {
  std::string error;
  const auto stranger = ribfarm::proto::readPublicKeyFile(file("stranger.pub"), error);
  ASSERT_TRUE(stranger) << error;
  ClientRun r = runClient({"-c", address, "--coordinator-key", file("coordinator.pub"), "--key", file("stranger.key"), "status"});
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("ribfarm: " + at + " refused this client's CURVE key (status 400): its public key " + *stranger +
                          " must be among the coordinator's --authorized-keys\n"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(FarmHarness::waitFor(
      [&] { return farm.coordinatorLog().find("refused CURVE key " + *stranger) != std::string::npos; }, 30s))
      << farm.coordinatorLog();
}

// A key taken for the coordinator's that is not: the coordinator cannot open the box.
TEST_F(CurveCoordinator, WrongCoordinatorKeyIsSaid) {
  ClientRun r = runClient({"-c", address, "--coordinator-key", file("stranger.pub"), "--key", file("authorized/artist.key"),
                           "status"});
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("ribfarm: " + at + " ended the CURVE handshake: is --coordinator-key its public key "
                          "(coordinator.pub)?\n"),
            std::string::npos)
      << r.output;
}

TEST_F(CurveCoordinator, AdmittedKeyIsServed) {
  ClientRun r = runClient({"-c", address, "--coordinator-key", file("coordinator.pub"), "--key",
                           file("authorized/artist.key"), "workers", "--json"});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("{\"workers\":["), std::string::npos) << r.output;
}

TEST_F(CurveCoordinator, WorkersLogTheSameReasons) {
  std::string said = at + " requires CURVE: give --coordinator-key (its public key, coordinator.pub) and --key (this "
                          "worker's secret key, whose public key the coordinator admits); trying again";
  std::string log = workerLogOnceItSays(farm, {"-c", address}, said);
  EXPECT_NE(log.find(said), std::string::npos) << log;

  std::string error;
  const auto stranger = ribfarm::proto::readPublicKeyFile(file("stranger.pub"), error);
  ASSERT_TRUE(stranger) << error;
  said = at + " refused this worker's CURVE key (status 400): its public key " + *stranger +
         " must be among the coordinator's --authorized-keys; trying again";
  log = workerLogOnceItSays(farm, {"-c", address, "--coordinator-key", file("coordinator.pub"), "--key", file("stranger.key")},
                            said);
  EXPECT_NE(log.find(said), std::string::npos) << log;
}

// CLI11 ends a bad parse with its own codes (109 for an extra argument, 105 for a failed
// check, 114 for too few values); the programs exit 2 for all of them.
TEST(CommandLine, ParseErrorsExitTwo) {
  std::string output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "status", "--no-such-option"}, output), 2) << output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "run", "x.rib", "--workers", "0"}, output), 2) << output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "submit"}, output), 2) << output;
  EXPECT_EQ(runProgram({RIBFARM_WORKER_BIN, "--slots", "0"}, output), 2) << output;
  EXPECT_EQ(runProgram({RIBFARM_COORDINATOR_BIN, "--retries", "-1"}, output), 2) << output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "--help"}, output), 0) << output;
}

TEST(CommandLine, SecondCoordinatorOnAStateDirectoryRefusesNamingTheFirst) {
  FarmHarness farm;
  const pid_t first = farm.startCoordinator();
  ASSERT_TRUE(FarmHarness::waitFor([&] { return farm.coordinatorLog().find("listening on") != std::string::npos; }, 30s));
  // Bounded: a second coordinator that does not refuse would serve for ever.
  auto [status, output] = runShell("timeout 30 " RIBFARM_COORDINATOR_BIN " --listen ipc://" + farm.dir() +
                                   "/second --state " + farm.dir() + "/state");
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("ribfarm-coordinator: " + farm.dir() + "/state is in use by another process (pid " +
                        std::to_string(first) + ")"),
            std::string::npos)
      << output;
  EXPECT_TRUE(farm.client().jobs());  // the first goes on
}

// --json writes every integer as a number, the 64-bit ones (ids, counts) too.
TEST(CommandLine, JsonIntegersAreNumbers) {
  FarmHarness farm;
  farm.startCoordinator();
  const uint64_t job = farm.submit(farm.writeFile("anim.rib", animationRib(1, 32, 24, 1)), farm.dir() + "/out");
  ASSERT_EQ(job, 1u);
  std::string output;
  ASSERT_EQ(runProgram({RIBFARM_BIN, "--json", "-c", farm.endpoint(), "status", "1"}, output), 0) << output;
  EXPECT_NE(output.find("{\"jobs\":[{\"jobId\":1,"), std::string::npos) << output;
  EXPECT_EQ(output.find("\"jobId\":\"1\""), std::string::npos) << output;
}

// `ribfarm run` ends at once when its output cannot be written, saying why, instead of
// waiting on a job paused for ever; a video's directory is made as --out's is.
TEST(CommandLine, OutputsAreMadeOrRefusedAtSubmission) {
  FarmHarness farm;
  const std::string rib = farm.writeFile("anim.rib", animationRib(1, 32, 24, 1));
  farm.writeFile("afile", "not a directory");
  auto [status, output] = runShell("timeout 60 " RIBFARM_BIN " run " + rib + " -o " + farm.dir() + "/afile/sub");
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("ribfarm: job 1 failed: output directory " + farm.dir() + "/afile/sub: cannot be written: Not a "
                        "directory"),
            std::string::npos)
      << output;

  farm.startCoordinator();
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  std::tie(status, output) = runShell("timeout 60 " RIBFARM_BIN " -c " + farm.endpoint() + " submit " + rib + " --out " +
                                      farm.dir() + "/out --video " + farm.dir() + "/vid/one.mkv --wait");
  EXPECT_EQ(status, 0) << output;
  EXPECT_TRUE(fs::exists(farm.dir() + "/vid/one.mkv")) << output;
}

// `ribfarm run` makes its farm's directory under $TMPDIR, removes it when stopped by
// SIGTERM (exiting 143, as a shell reports SIGTERM), and removes those of farms that died
// without cleaning up; a directory whose farm lives stays.
TEST(CommandLine, RunKeepsItsDirectoryUnderTmpdirAndCleansUp) {
  FarmHarness farm;
  const std::string tmp = farm.dir() + "/tmp";
  fs::create_directories(tmp);
  const std::string rib = farm.writeFile("anim.rib", animationRib(500, 16, 16, 1));
  auto [status, output] = runShell("cd " + farm.dir() + " && TMPDIR=" + tmp + " timeout 120 " RIBFARM_BIN " run " + rib +
                                   " -o out & pid=$!; for i in $(seq 300); do ls " + tmp +
                                   "/ribfarm-run-*/lock >/dev/null 2>&1 && break; sleep 0.1; done; ls -d " + tmp +
                                   "/ribfarm-run-*; sleep 0.5; kill -TERM $pid; wait $pid; echo \"exit $?\"");
  EXPECT_NE(output.find(tmp + "/ribfarm-run-"), std::string::npos) << output;
  EXPECT_NE(output.find("exit 143"), std::string::npos) << output;
  EXPECT_TRUE(fs::is_empty(tmp)) << output;

  const auto anHourAgo = fs::file_time_type::clock::now() - 1h;
  for (const std::string name : {"ribfarm-run-dead", "ribfarm-run-live"}) {
    farm.writeFile("tmp/" + name + "/lock", "1\n");
    fs::last_write_time(tmp + "/" + name + "/lock", anHourAgo);
  }
  const int live = open((tmp + "/ribfarm-run-live/lock").c_str(), O_RDWR);
  ASSERT_EQ(flock(live, LOCK_EX | LOCK_NB), 0);
  const std::string one = farm.writeFile("one.rib", animationRib(1, 32, 24, 1));
  std::tie(status, output) = runShell("cd " + farm.dir() + " && TMPDIR=" + tmp + " timeout 60 " RIBFARM_BIN " run " + one);
  EXPECT_EQ(status, 0) << output;
  EXPECT_FALSE(fs::exists(tmp + "/ribfarm-run-dead"));
  EXPECT_TRUE(fs::exists(tmp + "/ribfarm-run-live/lock"));
  close(live);
}

// Usage the client tells without a coordinator: half a key pair, a token file it cannot read.
TEST(CommandLine, HalfAKeyPairAndAnUnreadableTokenFileAreBadUsage) {
  std::string output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "--coordinator-key", "coordinator.pub", "status"}, output), 2);
  EXPECT_NE(output.find("ribfarm: --coordinator-key and --key go together"), std::string::npos) << output;
  FarmHarness scratch;
  const std::string rib = scratch.writeFile("one.rib", animationRib(1, 8, 8, 1));
  const std::string missing = scratch.dir() + "/no-token";
  EXPECT_EQ(runProgram({RIBFARM_BIN, "stream", rib, "--token-file", missing}, output), 2);
  EXPECT_NE(output.find("ribfarm: --token-file " + missing + ": cannot be read"), std::string::npos) << output;
}

// pause, resume and cancel act on the job they name (one no worker runs), watch follows it to
// its end, logs prints the job's diagnostics; a job the coordinator does not know is a failure.
TEST(CommandLine, JobCommandsActOnTheJobTheyName) {
  FarmHarness farm;
  farm.startCoordinator();
  std::string rib = animationRib(2, 16, 16, 1);
  const std::string world = "WorldBegin\n";
  rib.insert(rib.find(world) + world.size(), "Attribute \"user\" \"nosuchparam\" [1]\n");  // a warning in its log
  ASSERT_EQ(farm.submit(farm.writeFile("anim.rib", rib), farm.dir() + "/out"), 1u);
  const std::string at = farm.endpoint();
  std::string output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", at, "pause", "1"}, output), 0) << output;
  EXPECT_EQ(farm.jobStatus(1)->state(), "paused");
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", at, "resume", "1"}, output), 0) << output;
  EXPECT_EQ(farm.jobStatus(1)->state(), "queued");
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", at, "cancel", "1"}, output), 0) << output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", at, "watch", "1"}, output), 1) << output;
  EXPECT_NE(output.find("cancelled"), std::string::npos) << output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", at, "logs", "1"}, output), 0) << output;
  EXPECT_NE(output.find("warning: undeclared parameter \"nosuchparam\""), std::string::npos) << output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", at, "status", "7"}, output), 1) << output;
  EXPECT_NE(output.find("ribfarm: no job 7"), std::string::npos) << output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", at, "cancel", "7"}, output), 1) << output;
  EXPECT_NE(output.find("ribfarm: no job 7"), std::string::npos) << output;
}

}  // namespace

// A job whose shader does not compile is refused when it is submitted, with the compiler's
// messages, before anything reaches the farm (`ribfarm run` and `submit` read it alike).
TEST(CommandLine, AShaderThatDoesNotCompileFailsTheSubmission) {
  FarmHarness farm;
  farm.writeFile("looks/broken.sl", "surface broken()\n{\n  Ci = 1 +;\n}\n");
  const std::string rib = farm.writeFile(
      "broken.rib", "Option \"searchpath\" \"shader\" [\"looks:@\"]\nFormat 8 8 1\nDisplay \"b.tif\" \"file\" \"rgb\"\n"
                    "WorldBegin\nSurface \"broken\"\nSphere 1 -1 1 360\nWorldEnd\n");
  auto [status, output] = runShell("timeout 60 " RIBFARM_BIN " run " + rib + " -o " + farm.dir() + "/out");
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("ribfarm: " + farm.dir() + "/looks/broken.sl does not compile:\n" + farm.dir() +
                        "/looks/broken.sl:3:11: error: expected an expression, found ';'"),
            std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(farm.dir() + "/out/b.tif"));
}
