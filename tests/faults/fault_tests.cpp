// The fault-injection suite: a small bucketed animation rendered by a coordinator and workers
// in separate network namespaces while one fault is injected; every case ends with every
// frame present and bit-identical to ribrender, no task completed twice, and a report line
// (see FaultReport.h). The leader cases run two coordinators on one PostgreSQL database in a
// host of its own (NetnsFarm.h); their ledger is read from it. Durations and counts come from the environment (run-faults.sh sets
// the full values, CMakeLists.txt a shorter CI set):
//   RIBFARM_FAULTS_SEED        seed of the random kills (default: random, printed)
//   RIBFARM_FAULTS_KILLS       worker SIGKILLs in the kill case (default 5)
//   RIBFARM_FAULTS_STOP_S      how long a worker stays SIGSTOPped (default 6; the lease is 3)
//   RIBFARM_FAULTS_PARTITION_S how long a worker's link stays down (default 30)
//   RIBFARM_FAULTS_LOSS        packet loss on a worker's link (default 0.2)
//   RIBFARM_FAULTS_FRAMES      frames of the job (default 12; each 2x2 buckets)
//   RIBFARM_FAULTS_SAMPLES     pixel samples per side (default 12)
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <thread>

#include "farm/BlobHash.h"
#include "tests/faults/FarmLedger.h"
#include "tests/faults/FaultReport.h"
#include "tests/faults/NetnsFarm.h"
#include "tests/faults/ReferenceFrames.h"
#include "tests/support/farm/FarmHarness.h"
#ifdef RIBFARM_POSTGRESQL
#include "tests/support/postgres/PostgresServer.h"
#endif

namespace ribfarm::faults {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double knob(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void sleepSeconds(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

bool finished(const ribfarm::v1::JobStatus& s) {
  return s.state() == "done" || s.state() == "failed" || s.state() == "cancelled";
}

// Generous: the CI build renders under AddressSanitizer on two loaded cores.
constexpr auto kJobTimeout = 240s;
constexpr auto kJoinTimeout = 30s;

class FaultSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (geteuid() != 0 || !fs::exists("/usr/sbin/ip")) return;
    FaultScene scene;
    scene.frames = int(knob("RIBFARM_FAULTS_FRAMES", scene.frames));
    scene.samples = int(knob("RIBFARM_FAULTS_SAMPLES", scene.samples));
    reference_ = std::make_unique<ReferenceFrames>(scene, RIBFARM_BINARY_DIR "/tests/faults/reference");
  }
  static void TearDownTestSuite() { reference_.reset(); }

  void SetUp() override {
    if (geteuid() != 0 || !fs::exists("/usr/sbin/ip")) GTEST_SKIP() << "needs root and iproute2 (ip netns)";
  }

  // A farm of `workers` workers, all joined; the coordinator's state in `stateDir` if given.
  void startFarm(int workers, const std::string& stateDir = {}) {
    farm_ = std::make_unique<NetnsFarm>(workers);
    if (!stateDir.empty()) farm_->useStateDir(stateDir);
    farm_->startCoordinator();
    for (int i = 0; i < workers; ++i) farm_->startWorker(i);
    ASSERT_TRUE(farm_->waitWorkers(workers, kJoinTimeout)) << farm_->coordinatorLog();
  }

  // A farm of two coordinators on PostgreSQL: coordinator 0 leads, 1 stands by, `workers`
  // workers given both have joined. Skipped, as the standby tests are, where there are no
  // PostgreSQL server programs (the caller returns when IsSkipped()).
  void startLeaderFarm(int workers) {
    try {
      farm_ = std::make_unique<NetnsFarm>(workers, 2);
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()).find("no PostgreSQL server programs") != std::string::npos) GTEST_SKIP() << e.what();
      throw;
    }
    ASSERT_TRUE(farm_->startCoordinators(kJoinTimeout)) << farm_->coordinatorLog();
    for (int i = 0; i < workers; ++i) farm_->startWorker(i);
    ASSERT_TRUE(farm_->waitWorkers(workers, kJoinTimeout)) << farm_->logs();
  }

  // Submits the scene (its id to `job`) and waits for its first frame: a job still running
  // when the fault strikes, whose status then goes to `before` when given. A fatal failure
  // otherwise (the caller wraps it in ASSERT_NO_FATAL_FAILURE).
  void submitSceneAndWaitFirstFrame(const std::string& outDir, uint64_t& job,
                                    std::optional<ribfarm::v1::JobStatus>* before = nullptr) {
    job = submitScene(outDir);
    std::optional<ribfarm::v1::JobStatus> s;
    ASSERT_TRUE(test::FarmHarness::waitFor(
        [&] {
          s = farm_->job(job);
          return s && s->frames_done() >= 1;
        },
        kJobTimeout))
        << "no frame done\n" << farm_->coordinatorLog();
    ASSERT_FALSE(finished(*s)) << "the job ended before the fault";
    if (before) *before = s;
  }

  // Seconds from `since` until coordinator `k` (-1: either) answers as the leader; -1 if that
  // takes longer than `timeout`.
  double led(int k, Clock::time_point since, std::chrono::milliseconds timeout) {
    const bool ok = test::FarmHarness::waitFor([&] { return k < 0 ? farm_->leader() >= 0 : farm_->leads(k); }, timeout);
    return ok ? secondsSince(since) : -1;
  }

  uint64_t submitScene(const std::string& outDir) {
    submitted_ = Clock::now();
    uint64_t job = farm_->submit("faults", reference_->rib(), outDir, reference_->scene().buckets);
    EXPECT_NE(job, 0u) << farm_->coordinatorLog();
    return job;
  }

  // A worker among `candidates` holding a task now (chosen with `rng`), waiting for one up
  // to `timeout`; -1 when none did (the job ended first).
  int busyWorker(std::mt19937& rng, std::chrono::milliseconds timeout) {
    int chosen = -1;
    test::FarmHarness::waitFor(
        [&] {
          std::vector<int> busy;
          for (int i = 0; i < farm_->workerCount(); ++i)
            if (farm_->workerRunning(i) && !farm_->tasksHeldBy(i).empty()) busy.push_back(i);
          if (busy.empty()) return false;
          chosen = busy[std::uniform_int_distribution<size_t>(0, busy.size() - 1)(rng)];
          return true;
        },
        timeout);
    return chosen;
  }

  // Seconds from `since` until each of `tasks` is done or leased to a worker other than
  // `faulted`; -1 if that takes longer than `timeout`.
  double recovered(const std::set<uint64_t>& tasks, int faulted, Clock::time_point since,
                   std::chrono::milliseconds timeout) {
    bool ok = test::FarmHarness::waitFor(
        [&] {
          auto holders = farm_->taskHolders();
          auto done = tasksDone(farm_->stateSource(), tasks);
          for (uint64_t t : tasks) {
            auto h = holders.find(t);
            if (!done.count(t) && (h == holders.end() || h->second < 0 || h->second == faulted)) return false;
          }
          return true;
        },
        timeout);
    return ok ? secondsSince(since) : -1;
  }

  // Waits for the job's end and checks and reports it: done, every frame bit-identical, no
  // duplicate completion, every task done.
  void finish(uint64_t job, const std::string& outDir, const std::string& fault, double recoverSeconds = -1,
              const std::string& recoverMeaning = {}) {
    FaultReport report;
    report.fault = fault;
    report.recoverSeconds = recoverSeconds;
    report.recoverMeaning = recoverMeaning;
    auto status = farm_->waitJob(job, kJobTimeout);
    report.jobSeconds = secondsSince(submitted_);
    const auto lost = reference_->lostFrames(outDir);
    report.framesLost = int(lost.size());
    report.ledger = readLedger(farm_->stateSource(), job, farm_->coordinatorLog());
    if (!status) report.fault += " [job did not end]";
    publish(report);
    ASSERT_TRUE(status.has_value()) << "job did not end in time\n" << farm_->logs();
    EXPECT_EQ(status->state(), "done") << status->error() << "\n" << farm_->logs();
    for (const std::string& l : lost) ADD_FAILURE() << "lost frame " << l;
    EXPECT_EQ(report.ledger.duplicateCompletions, 0);
    EXPECT_EQ(report.ledger.tasksDone, report.ledger.tasks);
  }

  std::string out(const std::string& name) const { return farm_->dir() + "/" + name; }

  static std::unique_ptr<ReferenceFrames> reference_;
  std::unique_ptr<NetnsFarm> farm_;
  Clock::time_point submitted_;
};

std::unique_ptr<ReferenceFrames> FaultSuite::reference_;

TEST_F(FaultSuite, WorkerSigkillAtRandomMoments) {
  const unsigned seed = unsigned(knob("RIBFARM_FAULTS_SEED", double(std::random_device{}())));
  const int kills = int(knob("RIBFARM_FAULTS_KILLS", 5));
  std::printf("worker SIGKILL: seed %u (RIBFARM_FAULTS_SEED=%u repeats it), %d kills\n", seed, seed, kills);
  std::mt19937 rng(seed);
  startFarm(3);
  const uint64_t job = submitScene(out("frames"));
  double worst = 0;
  int done = 0;
  for (; done < kills; ++done) {
    sleepSeconds(std::uniform_real_distribution<double>(0.1, 1.0)(rng));
    const int victim = busyWorker(rng, 20s);
    if (victim < 0) break;  // the job ended
    const auto held = farm_->tasksHeldBy(victim);
    const auto at = Clock::now();
    farm_->killWorker(victim);
    std::printf("  kill %d: worker %d holding %zu task(s) at %.2f s\n", done + 1, victim, held.size(),
                secondsSince(submitted_));
    sleepSeconds(std::uniform_real_distribution<double>(0.0, 1.0)(rng));
    farm_->startWorker(victim);
    const double r = recovered(held, victim, at, 30s);
    ASSERT_GE(r, 0) << "the killed worker's tasks were not run again within 30 s\n" << farm_->coordinatorLog();
    worst = std::max(worst, r);
  }
  EXPECT_GE(done, 1) << "the job ended before any worker could be killed";
  finish(job, out("frames"),
         "worker SIGKILL x" + std::to_string(done) + " (seed " + std::to_string(seed) + ")", worst,
         "its tasks leased again, worst");
}

TEST_F(FaultSuite, WorkerSigstopPastLeaseThenSigcont) {
  const double stopSeconds = knob("RIBFARM_FAULTS_STOP_S", 6);
  std::mt19937 rng(1);
  startFarm(2);
  const uint64_t job = submitScene(out("frames"));
  const int victim = busyWorker(rng, 20s);
  ASSERT_GE(victim, 0);
  const auto held = farm_->tasksHeldBy(victim);
  const auto at = Clock::now();
  farm_->signalWorker(victim, SIGSTOP);
  double r = recovered(held, victim, at, std::chrono::milliseconds(int(stopSeconds * 1000)));
  sleepSeconds(std::max(0.0, stopSeconds - secondsSince(at)));
  farm_->signalWorker(victim, SIGCONT);
  // The other worker may still be busy when the lease lapses: its tasks then wait their turn.
  if (r < 0) r = recovered(held, victim, at, 60s);
  EXPECT_GE(r, 0) << "the stopped worker's tasks were not run elsewhere within 60 s";
  char fault[64];
  std::snprintf(fault, sizeof fault, "worker SIGSTOP %.0f s, SIGCONT", stopSeconds);
  finish(job, out("frames"), fault, r, "its tasks leased elsewhere");
  EXPECT_TRUE(farm_->waitWorkers(2, kJoinTimeout)) << "the resumed worker did not join again";
}

TEST_F(FaultSuite, WorkerPartitionedThenHealed) {
  const double partitionSeconds = knob("RIBFARM_FAULTS_PARTITION_S", 30);
  std::mt19937 rng(2);
  startFarm(3);
  const uint64_t job = submitScene(out("frames"));
  const int victim = busyWorker(rng, 20s);
  ASSERT_GE(victim, 0);
  const auto held = farm_->tasksHeldBy(victim);
  const auto at = Clock::now();
  farm_->net().setSpokeLink(victim, false);
  double r = recovered(held, victim, at, std::chrono::milliseconds(int(partitionSeconds * 1000)));
  sleepSeconds(std::max(0.0, partitionSeconds - secondsSince(at)));
  farm_->net().setSpokeLink(victim, true);
  if (r < 0) r = recovered(held, victim, at, 60s);  // as above: the others may have been busy
  EXPECT_GE(r, 0) << "the cut-off worker's tasks were not run elsewhere within 60 s";
  const auto healed = Clock::now();
  EXPECT_TRUE(farm_->waitWorkers(3, kJoinTimeout)) << "the worker did not join again after the link came back\n"
                                                   << farm_->coordinatorLog();
  std::printf("  the worker joined again %.1f s after its link came back\n", secondsSince(healed));
  char fault[64];
  std::snprintf(fault, sizeof fault, "worker partitioned %.0f s", partitionSeconds);
  finish(job, out("frames"), fault, r, "its tasks leased elsewhere");
}

TEST_F(FaultSuite, PacketLossOnAWorkersLink) {
  const double loss = knob("RIBFARM_FAULTS_LOSS", 0.2);
  startFarm(2);
  farm_->net().setSpokeLoss(0, loss);
  const uint64_t job = submitScene(out("frames"));
  char fault[64];
  std::snprintf(fault, sizeof fault, "%.0f%% packet loss on worker 0's link", loss * 100);
  finish(job, out("frames"), fault);
  farm_->net().setSpokeLoss(0, 0);
}

TEST_F(FaultSuite, CoordinatorSigkillMidJobThenRestart) {
  startFarm(2);
  uint64_t job = 0;
  std::optional<ribfarm::v1::JobStatus> before;
  ASSERT_NO_FATAL_FAILURE(submitSceneAndWaitFirstFrame(out("frames"), job, &before));
  farm_->killCoordinator();
  std::printf("  coordinator killed with %d of %d tasks done\n", before->tasks_done(), before->tasks_total());
  sleepSeconds(1);
  const auto restarted = Clock::now();
  farm_->startCoordinator();
  // Recovered when a task completes that was not done before the kill (the workers have
  // found the new coordinator and work goes on).
  double r = -1;
  if (test::FarmHarness::waitFor(
          [&] {
            auto s = farm_->job(job);
            return s && (s->tasks_done() > before->tasks_done() || finished(*s));
          },
          60s))
    r = secondsSince(restarted);
  EXPECT_GE(r, 0) << "no task completed within 60 s of the restart";
  finish(job, out("frames"), "coordinator SIGKILL mid-job, restart", r, "next task done after restart");
}

TEST_F(FaultSuite, CoordinatorDiskFullPausesThenResumes) {
  // The state and output directories on a small file system the test fills up.
  farm_ = std::make_unique<NetnsFarm>(2);
  farm_->mountTmpfs(farm_->dir() + "/disk", size_t(knob("RIBFARM_FAULTS_DISK_MB", 8) * 1024 * 1024));
  farm_->useStateDir(farm_->dir() + "/disk/state");
  farm_->startCoordinator();
  for (int i = 0; i < 2; ++i) farm_->startWorker(i);
  ASSERT_TRUE(farm_->waitWorkers(2, kJoinTimeout));
  const std::string frames = farm_->dir() + "/disk/frames";
  uint64_t job = 0;
  ASSERT_NO_FATAL_FAILURE(submitSceneAndWaitFirstFrame(frames, job));
  // Fill the disk to the last byte.
  const std::string filler = farm_->dir() + "/disk/filler";
  {
    std::ofstream f(filler, std::ios::binary);
    const std::string chunk(64 * 1024, 'x');
    while (f.write(chunk.data(), std::streamsize(chunk.size())) && f.flush()) {
    }
  }
  std::optional<ribfarm::v1::JobStatus> paused;
  const bool didPause = test::FarmHarness::waitFor(
      [&] {
        paused = farm_->job(job);
        return paused && (paused->state() == "paused" || finished(*paused));
      },
      60s);
  EXPECT_TRUE(didPause && paused->state() == "paused")
      << "the job did not pause when the disk filled: " << (paused ? paused->state() + " " + paused->error() : "")
      << "\n" << farm_->coordinatorLog();
  if (paused) std::printf("  while full: job %s, error: %s\n", paused->state().c_str(), paused->error().c_str());
  EXPECT_FALSE(paused && paused->error().empty()) << "a paused job must say why";
  // The operator's part, as the error says: free space, then resume.
  fs::remove(filler);
  const auto freed = Clock::now();
  auto resumed = farm_->client().control(job, ribfarm::v1::JobControl::RESUME);
  EXPECT_TRUE(resumed && resumed->ok()) << (resumed ? resumed->error() : "no answer");
  double r = -1;
  const int doneWhenFull = paused ? paused->tasks_done() : 0;
  if (test::FarmHarness::waitFor(
          [&] {
            auto s = farm_->job(job);
            return s && (s->tasks_done() > doneWhenFull || finished(*s));
          },
          60s))
    r = secondsSince(freed);
  EXPECT_GE(r, 0) << "no task completed within 60 s of freeing space and resuming";
  finish(job, frames, "coordinator disk full, freed, resumed", r, "next task done after free + resume");
}

TEST_F(FaultSuite, CorruptedWorkerBlobCacheIsRefetched) {
  startFarm(2);
  const uint64_t first = submitScene(out("first"));
  auto status = farm_->waitJob(first, kJobTimeout);
  ASSERT_TRUE(status && status->state() == "done") << farm_->coordinatorLog();
  // Flip every byte of every cached blob (same sizes, so only the hash can tell).
  int corrupted = 0;
  for (int i = 0; i < 2; ++i)
    for (const auto& entry : fs::directory_iterator(farm_->cacheDir(i) + "/blobs")) {
      if (!entry.is_regular_file()) continue;
      std::string data = farm::readWholeFile(entry.path().string()).value_or("");
      for (char& c : data) c = char(c ^ 0x5a);
      std::ofstream(entry.path(), std::ios::binary | std::ios::trunc) << data;
      ++corrupted;
    }
  ASSERT_GT(corrupted, 0) << "the workers cached nothing";
  const uint64_t second = submitScene(out("second"));
  finish(second, out("second"), "worker blob cache corrupted (" + std::to_string(corrupted) + " blobs)");
}

#ifdef RIBFARM_POSTGRESQL
// The leader cases: "recover" is from the fault (from the restart for PostgreSQL) until a
// coordinator answers as the leader, which must be within 10 s.
constexpr auto kLeadWithin = 10s;

TEST_F(FaultSuite, LeaderSigkillMidJobStandbyLeads) {
  ASSERT_NO_FATAL_FAILURE(startLeaderFarm(2));
  if (IsSkipped()) return;
  uint64_t job = 0;
  ASSERT_NO_FATAL_FAILURE(submitSceneAndWaitFirstFrame(out("frames"), job));
  const auto killed = Clock::now();
  farm_->killCoordinator(0);
  const double r = led(1, killed, kLeadWithin);
  EXPECT_GE(r, 0) << "the standby did not lead within 10 s of the leader's SIGKILL\n" << farm_->coordinatorLog(1);
  EXPECT_NE(farm_->coordinatorLog(1).find("took the leader lease (epoch 2)"), std::string::npos) << farm_->coordinatorLog(1);
  finish(job, out("frames"), "leader coordinator SIGKILL mid-job, standby", r, "the standby leads");
}

TEST_F(FaultSuite, LeaderPartitionedFromPostgresql) {
  const double partitionSeconds = knob("RIBFARM_FAULTS_PARTITION_S", 30);
  ASSERT_NO_FATAL_FAILURE(startLeaderFarm(2));
  if (IsSkipped()) return;
  uint64_t job = 0;
  ASSERT_NO_FATAL_FAILURE(submitSceneAndWaitFirstFrame(out("frames"), job));
  // The database's end of the leader's link goes down: the leader sees silence from
  // PostgreSQL, and still reaches its workers and the test.
  const auto cut = Clock::now();
  farm_->net().setDatabaseLink(0, false);
  const double r = led(1, cut, kLeadWithin);
  EXPECT_GE(r, 0) << "the standby did not lead within 10 s of the leader's partition from PostgreSQL\n"
                  << farm_->coordinatorLog(1);
  EXPECT_TRUE(test::FarmHarness::waitFor(
      [&] { return farm_->coordinatorLog(0).find("stops leading") != std::string::npos; }, 30s))
      << "the cut-off leader did not stop leading\n" << farm_->coordinatorLog(0);
  EXPECT_FALSE(farm_->leads(0)) << "two leaders";
  sleepSeconds(std::max(0.0, partitionSeconds - secondsSince(cut)));
  farm_->net().setDatabaseLink(0, true);
  char fault[80];
  std::snprintf(fault, sizeof fault, "leader partitioned from PostgreSQL %.0f s", partitionSeconds);
  finish(job, out("frames"), fault, r, "the standby leads");
  EXPECT_FALSE(farm_->leads(0)) << "the old leader leads again beside the new one\n" << farm_->coordinatorLog(0);
}

TEST_F(FaultSuite, PostgresqlSigkillMidJobThenRestart) {
  ASSERT_NO_FATAL_FAILURE(startLeaderFarm(2));
  if (IsSkipped()) return;
  uint64_t job = 0;
  ASSERT_NO_FATAL_FAILURE(submitSceneAndWaitFirstFrame(out("frames"), job));
  ASSERT_EQ(farm_->databaseServer()->kill(), "");
  const auto killed = Clock::now();
  // The leader cannot renew its lease: it stops leading, and nobody leads without the database.
  EXPECT_TRUE(test::FarmHarness::waitFor(
      [&] { return farm_->coordinatorLog(0).find("stops leading") != std::string::npos; }, 30s))
      << farm_->coordinatorLog(0);
  std::printf("  the leader stopped leading %.1f s after PostgreSQL's SIGKILL\n", secondsSince(killed));
  EXPECT_EQ(farm_->leader(), -1) << "a coordinator leads with no database";
  ASSERT_EQ(farm_->databaseServer()->restart(), "");
  const auto restarted = Clock::now();
  const double r = led(-1, restarted, kLeadWithin);
  EXPECT_GE(r, 0) << "no coordinator led within 10 s of PostgreSQL's restart\n" << farm_->coordinatorLog();
  finish(job, out("frames"), "PostgreSQL SIGKILL mid-job, restart", r, "a coordinator leads after restart");
}
#endif  // RIBFARM_POSTGRESQL

}  // namespace
}  // namespace ribfarm::faults
