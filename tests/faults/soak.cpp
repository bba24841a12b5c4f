// The soak: many small jobs from several clients at once for a bounded time while workers
// join and leave (SIGKILL, SIGTERM, new ones started), with the coordinator's resident
// memory sampled every second. With --leader-churn two coordinators share one PostgreSQL
// database and the leader is SIGKILLed or SIGTERMed at random intervals, the other must lead
// within 30 s, and the stopped one comes back as a standby. At the end every job must be done
// with frames bit-identical to ribrender, no task lost (not done) or completed twice (state
// DB and logs), no client (one FarmClient each, for the whole run) unanswered for 60 s, and
// the memory flat: each coordinator's last sample within 1.5x plus 32 MB of the first taken
// after warm-up. Prints the counts, the takeovers, the RSS once a minute
// and first/last/max; exits 0 when all holds. Needs root (netns).
//   faults_soak [--minutes 15] [--clients 3] [--workers 3] [--seed N] [--leader-churn [--leader-every 30]]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "tests/faults/FarmLedger.h"
#include "tests/faults/NetnsFarm.h"
#include "tests/faults/ReferenceFrames.h"

namespace {

using namespace ribfarm::faults;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

long residentKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long value = 0;
  while (status >> key) {
    if (key == "VmRSS:") {
      status >> value;
      return value;
    }
    status.ignore(4096, '\n');
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"faults_soak: many small jobs, workers joining and leaving, coordinator memory sampled"};
  double minutes = 15;
  int clients = 3, workers = 3;
  bool leaderChurn = false;
  double leaderEvery = 30;
  unsigned seed = std::random_device{}();
  app.add_option("--minutes", minutes, "how long clients keep submitting")->check(CLI::PositiveNumber);
  app.add_option("--clients", clients, "clients submitting at once")->check(CLI::PositiveNumber);
  app.add_option("--workers", workers, "worker namespaces (workers come and go in them)")->check(CLI::Range(2, 16));
  app.add_option("--seed", seed, "seed of the worker and leader churn");
  app.add_flag("--leader-churn", leaderChurn,
               "two coordinators on one PostgreSQL database, the leader SIGKILLed or SIGTERMed now and then and "
               "started again as a standby");
  app.add_option("--leader-every", leaderEvery, "mean seconds between leader stops (each 0.5x to 1.5x of it)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (geteuid() != 0) {
    std::fprintf(stderr, "faults_soak: needs root (ip netns)\n");
    return 77;
  }
  std::printf("soak: %.1f min, %d clients, %d workers, seed %u%s\n", minutes, clients, workers, seed,
              leaderChurn ? ", two coordinators on PostgreSQL, leader churn" : "");

  FaultScene scene;
  scene.frames = 2;
  scene.width = 32;
  scene.height = 24;
  scene.samples = 2;
  scene.buckets = "2x1";
  ReferenceFrames reference(scene, RIBFARM_BINARY_DIR "/tests/faults/reference");
  NetnsFarm farm(workers, leaderChurn ? 2 : 1);
  const int coordinators = farm.coordinatorCount();
  if (!farm.startCoordinators(30s)) {
    std::fprintf(stderr, "faults_soak: the coordinators did not start\n%s", farm.logs().c_str());
    return 1;
  }
  for (int i = 0; i < workers; ++i) farm.startWorker(i);
  if (!farm.waitWorkers(workers, 30s)) {
    std::fprintf(stderr, "faults_soak: workers did not join\n%s", farm.logs().c_str());
    return 1;
  }

  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(minutes * 60));
  std::mutex mutex;  // guards jobs, the farm's process tables and the samples
  std::vector<std::pair<uint64_t, std::string>> jobs;  // id, out dir
  std::vector<std::vector<long>> rss(static_cast<size_t>(coordinators));  // each coordinator's, every second
  int refused = 0;
  // Each client keeps its FarmClient for the whole run, takeovers and all: one that no
  // coordinator answers for longer than a takeover and a request's timeout can take is
  // stranded, and fails the soak (its thread stops submitting).
  constexpr auto kStranded = 60s;
  std::atomic<int> unanswered{0}, stranded{0};
  const auto answered = [&](const auto& reply, Clock::time_point& lastAnswer) {
    if (reply) lastAnswer = Clock::now();
    else ++unanswered;
    return Clock::now() - lastAnswer < kStranded;
  };

  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c)
    threads.emplace_back([&, c] {
      auto client = farm.newClient(10s);
      auto lastAnswer = Clock::now();
      const auto strand = [&] {
        ++stranded;
        std::fprintf(stderr, "soak: client %d unanswered for %lld s: %s\n", c,
                     static_cast<long long>(std::chrono::duration_cast<std::chrono::seconds>(kStranded).count()),
                     client->failure().message.c_str());
      };
      for (int n = 0; Clock::now() < deadline; ++n) {
        ribfarm::v1::JobSubmit job;
        job.set_name("soak-" + std::to_string(c) + "-" + std::to_string(n));
        job.set_rib(reference.rib());
        job.set_buckets(scene.buckets);
        const std::string out = farm.dir() + "/jobs/" + job.name();
        job.set_out_dir(out);
        auto reply = client->submit(job);
        if (!answered(reply, lastAnswer)) return strand();
        if (!reply || !reply->error().empty()) {
          {
            std::lock_guard lock(mutex);
            ++refused;
          }
          std::this_thread::sleep_for(200ms);
          continue;
        }
        {
          std::lock_guard lock(mutex);
          jobs.emplace_back(reply->job_id(), out);
        }
        // One job in flight per client: wait for it (bounded) before the next.
        for (auto until = Clock::now() + 60s; Clock::now() < until;) {
          auto list = client->jobs(reply->job_id());
          if (!answered(list, lastAnswer)) return strand();
          if (list && list->jobs_size() && (list->jobs(0).state() == "done" || list->jobs(0).state() == "failed")) break;
          std::this_thread::sleep_for(50ms);
        }
      }
    });
  std::atomic<bool> churning{true};
  std::thread sampler([&] {
    for (int minute = 0; churning; std::this_thread::sleep_for(1s)) {
      std::lock_guard lock(mutex);
      std::string line;
      char part[96];
      for (int k = 0; k < coordinators; ++k) {
        if (!farm.coordinatorRunning(k)) {  // stopped by the churn: no sample
          std::snprintf(part, sizeof part, " | coordinator %d stopped", k);
        } else {
          rss[size_t(k)].push_back(residentKb(farm.coordinatorPid(k)));
          std::snprintf(part, sizeof part, " | coordinator %d pid %d %.1f MB", k, int(farm.coordinatorPid(k)),
                        double(rss[size_t(k)].back()) / 1024.0);
        }
        line += part;
      }
      if (Clock::now() >= start + std::chrono::minutes(minute)) {
        std::printf("soak: RSS at %d min%s\n", minute++, line.c_str());
        std::fflush(stdout);
      }
    }
  });

  // The churn runs on this thread, which outlives the farm's processes: a child started with
  // PR_SET_PDEATHSIG dies with the thread that started it. Workers: every 1-4 s one is
  // SIGKILLed or SIGTERMed (one always kept) or started in an empty namespace. The leader:
  // stopped (SIGKILL or SIGTERM) every 0.5-1.5x --leader-every; the other must lead within
  // 30 s (the takeover time is from the stop until it answers as the leader), then the
  // stopped one starts again, as a standby.
  std::mt19937 rng(seed);
  int kills = 0, terms = 0, starts = 0;
  int leaderKills = 0, leaderTerms = 0, takeovers = 0, noTakeover = 0;
  std::vector<double> takeoverSeconds;
  const auto after = [&](double lo, double hi) {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(std::uniform_real_distribution<double>(lo, hi)(rng)));
  };
  auto nextWorker = after(1, 4);
  auto nextLeader = leaderChurn ? after(0.5 * leaderEvery, 1.5 * leaderEvery) : Clock::time_point::max();
  while (Clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
    if (Clock::now() >= nextWorker) {
      nextWorker = after(1, 4);
      std::lock_guard lock(mutex);
      const int i = std::uniform_int_distribution<int>(0, workers - 1)(rng);
      int running = 0;
      for (int w = 0; w < workers; ++w) running += farm.workerRunning(w);
      if (!farm.workerRunning(i)) {
        farm.startWorker(i);
        ++starts;
      } else if (running > 1) {
        if (rng() % 2) {
          farm.killWorker(i);
          ++kills;
        } else {
          farm.stopWorker(i, 3s);  // a clean leave
          ++terms;
        }
      }
    }
    if (Clock::now() >= nextLeader) {
      const int was = farm.leader();
      if (was < 0) {
        nextLeader = after(1, 2);  // a takeover under way: look again in a moment
        continue;
      }
      const int other = 1 - was;
      const bool term = rng() % 2;
      {
        std::lock_guard lock(mutex);
        if (term) farm.stopCoordinator(was, 10s);
        else farm.killCoordinator(was);
      }
      const auto stopped = Clock::now();
      ++(term ? leaderTerms : leaderKills);
      bool led = false;
      for (; !led && Clock::now() < stopped + 30s; std::this_thread::sleep_for(100ms)) led = farm.leads(other);
      const double took = std::chrono::duration<double>(Clock::now() - stopped).count();
      if (led) {
        ++takeovers;
        takeoverSeconds.push_back(took);
      } else {
        ++noTakeover;
      }
      std::printf("soak: leader %d %s at %.0f s; %s %.1f s later\n", was, term ? "SIGTERM" : "SIGKILL",
                  std::chrono::duration<double>(stopped - start).count(),
                  led ? ("coordinator " + std::to_string(other) + " led").c_str() : "no coordinator led", took);
      std::fflush(stdout);
      {
        std::lock_guard lock(mutex);
        farm.startCoordinator(was);
      }
      nextLeader = after(0.5 * leaderEvery, 1.5 * leaderEvery);
    }
  }
  for (std::thread& t : threads) t.join();
  churning = false;
  sampler.join();
  for (int i = 0; i < workers; ++i)
    if (!farm.workerRunning(i)) farm.startWorker(i);

  // Every job must end; then count.
  int done = 0, failed = 0, framesLost = 0;
  auto checker = farm.newClient(10s);
  const auto ended = [&](uint64_t id) {
    std::optional<ribfarm::v1::JobStatus> last;
    for (auto until = Clock::now() + 120s; Clock::now() < until; std::this_thread::sleep_for(50ms)) {
      auto list = checker->jobs(id);
      if (list && list->jobs_size()) last = list->jobs(0);
      if (last && (last->state() == "done" || last->state() == "failed" || last->state() == "cancelled")) return last;
    }
    return std::optional<ribfarm::v1::JobStatus>();
  };
  for (const auto& [id, out] : jobs) {
    auto status = ended(id);
    if (status && status->state() == "done") ++done;
    else {
      ++failed;
      std::fprintf(stderr, "job %llu: %s %s\n", static_cast<unsigned long long>(id),
                   status ? status->state().c_str() : "did not end", status ? status->error().c_str() : checker->failure().message.c_str());
    }
    for (const std::string& l : reference.lostFrames(out)) {
      ++framesLost;
      std::fprintf(stderr, "lost frame %s\n", l.c_str());
    }
  }
  const FarmLedger ledger = readLedger(farm.stateSource(), 0, farm.coordinatorLog());
  const int tasksLost = ledger.tasks - ledger.tasksDone;
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("soak: %zu jobs (%d done, %d failed, %d refused) in %.0f s, %d tasks, %d attempts redone\n",
              jobs.size(), done, failed, refused, seconds, ledger.tasks, ledger.attemptsRedone);
  std::printf("soak: workers churned: %d SIGKILL, %d SIGTERM, %d started; late results rejected %d; requests "
              "unanswered %d; clients stranded %d\n",
              kills, terms, starts, ledger.resultsRejected, unanswered.load(), stranded.load());
  char summary[512];
  std::snprintf(summary, sizeof summary,
                "SOAK %.1f min, %zu jobs from %d clients, %d worker SIGKILL/%d SIGTERM/%d starts | tasks lost %d | "
                "duplicate completions %d | frames lost %d",
                minutes, jobs.size(), clients, kills, terms, starts, tasksLost, ledger.duplicateCompletions, framesLost);
  const auto report = [&](const char* line) {
    std::printf("%s\n", line);
    if (const char* path = std::getenv("RIBFARM_FAULTS_REPORT")) std::ofstream(path, std::ios::app) << line << "\n";
  };
  report(summary);
  if (leaderChurn) {
    const double worst = takeoverSeconds.empty() ? 0 : *std::max_element(takeoverSeconds.begin(), takeoverSeconds.end());
    double mean = 0;
    for (double t : takeoverSeconds) mean += t / double(takeoverSeconds.size());
    std::snprintf(summary, sizeof summary,
                  "SOAK leader churn: %d SIGKILL/%d SIGTERM | %d takeovers (mean %.1f s, worst %.1f s) | %d without a "
                  "leader within 30 s",
                  leaderKills, leaderTerms, takeovers, mean, worst, noTakeover);
    report(summary);
  }
  // Warm-up: the first 10% of the samples (the database's cache, allocator arenas) are not
  // "first". Under leader churn a sample series spans the processes of one coordinator slot.
  bool flat = true;
  for (int k = 0; k < coordinators; ++k) {
    const std::vector<long>& series = rss[size_t(k)];
    if (series.empty()) continue;
    const size_t warm = std::min(series.size() - 1, series.size() / 10);
    const long first = series[warm], last = series.back();
    const long max = *std::max_element(series.begin(), series.end());
    const bool itsFlat = last <= first * 3 / 2 + 32 * 1024;
    flat = flat && itsFlat;
    std::snprintf(summary, sizeof summary,
                  "SOAK coordinator %d RSS first %.1f MB (after %zu s warm-up) | last %.1f MB | max %.1f MB | "
                  "%.1f KB per job | %s",
                  k, first / 1024.0, warm, last / 1024.0, max / 1024.0,
                  jobs.empty() ? 0.0 : double(last - first) / double(jobs.size()), itsFlat ? "flat" : "GROWING");
    report(summary);
  }
  const bool ok = failed == 0 && tasksLost == 0 && ledger.duplicateCompletions == 0 && framesLost == 0 && flat &&
                  noTakeover == 0 && stranded == 0 && !jobs.empty();
  if (!ok) std::printf("soak: FAILED\n");
  return ok ? 0 : 1;
}
