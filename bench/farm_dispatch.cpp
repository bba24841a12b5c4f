// Coordinator dispatch throughput: no-op tasks (workers answer at once, nothing rendered or
// written) through a real coordinator and workers on ipc, each task leased, recorded in the
// state database, returned and accepted. Prints tasks per second with the state in SQLite,
// then on PostgreSQL and the ratio of the two; the goal is 10,000/s (Pixar's Tractor
// advertises 500/s). PostgreSQL is a server of the benchmark's own (PostgresServer.h: on a Unix
// socket, fsync off, as SQLite's synchronous=NORMAL syncs no commit either), or --postgresql URI's.
// With --curve every connection is CURVE-encrypted and authenticated, as across hosts.
// With --small-jobs N the load is the soak's instead (faults_soak: many small jobs, each
// waited for): --clients clients each submit two-frame no-op jobs of 2x1 buckets one after
// another, polling each every 5 ms until it is done, N jobs in all; it prints jobs per
// second. On PostgreSQL the coordinator leads under the leader lease (CoordinatorReplica), as
// every coordinator on PostgreSQL does, so each turn's commit is fenced by its epoch.
//   bench_farm_dispatch [--tasks N] [--workers N] [--slots N] [--curve] [--postgresql URI|off]
//                       [--small-jobs N [--clients N]]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "client/farmclient/FarmClient.h"
#include "server/Coordinator.h"
#include "server/CoordinatorReplica.h"
#include "worker/Worker.h"
#ifdef RIBFARM_POSTGRESQL
#include "tests/support/postgres/PostgresServer.h"
#endif

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// A farm of one run on ipc, with the state in `database` ("": SQLite in the state
// directory): the coordinator and the workers are threads of this process, stopped and
// joined by the destructor. `ready` is false when it could not start (the reason printed).
struct BenchFarm {
  BenchFarm(const std::string& database, int workers, int slots, bool curve, bool leased) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    cs.endpoint = "ipc://" + dir + "/coordinator";
    cs.stateDir = dir + "/state";
    cs.stateDatabase = database;
    cs.verbose = false;
    if (curve) {
      // One pair for the coordinator, one shared by the workers and the client.
      fs::create_directories(dir + "/authorized");
      std::string error = ribfarm::proto::writeCurveKeyPair(dir + "/coordinator", ribfarm::proto::generateCurveKeyPair());
      if (error.empty()) error = ribfarm::proto::writeCurveKeyPair(dir + "/authorized/peer", ribfarm::proto::generateCurveKeyPair());
      if (error.empty()) keys = ribfarm::proto::loadCurveClientKeys(dir + "/coordinator.pub", dir + "/authorized/peer.key", error);
      if (!keys) {
        std::fprintf(stderr, "bench_farm_dispatch: %s\n", error.c_str());
        return;
      }
      cs.curve.secretKeyFile = dir + "/coordinator.key";
      cs.curve.authorizedKeys = {dir + "/authorized"};
    }
    if (leased)
      coordinator = std::thread([this] {
        ribfarm::server::CoordinatorReplica(cs, cs.endpoint, [](ribfarm::server::Coordinator&) { return nullptr; }).run(stop);
      });
    else
      coordinator = std::thread([this] { ribfarm::server::Coordinator(cs).run(stop); });
    for (int i = 0; i < workers; ++i)
      workerThreads.emplace_back([this, i, slots] {
        ribfarm::worker::WorkerSettings ws;
        ws.coordinator = cs.endpoint;
        ws.cacheDir = dir + "/worker-" + std::to_string(i);
        ws.slots = slots;
        ws.verbose = false;
        ws.curve = keys;
        ribfarm::worker::Worker(ws).run(stop);
      });
    auto client = newClient();
    // Wait for every worker to say hello (to the leader, once one leads).
    for (;;) {
      auto list = client->workers();
      if (list && list->workers_size() == workers) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ready = true;
  }
  ~BenchFarm() {
    stop = true;
    if (coordinator.joinable()) coordinator.join();
    for (auto& t : workerThreads) t.join();
    fs::remove_all(dir);
  }
  std::unique_ptr<ribfarm::farmclient::FarmClient> newClient() const {
    auto client = std::make_unique<ribfarm::farmclient::FarmClient>(cs.endpoint, std::chrono::seconds(60));
    if (keys) client->useCurve(*keys);
    return client;
  }

  const std::string dir = "/tmp/ribfarm-bench-dispatch-" + std::to_string(getpid());
  ribfarm::server::CoordinatorSettings cs;
  std::optional<ribfarm::proto::CurveClientKeys> keys;
  std::atomic<bool> stop{false};
  std::thread coordinator;
  std::vector<std::thread> workerThreads;
  bool ready = false;
};

const char* stateName(const std::string& database) { return database.empty() ? "in SQLite" : "on PostgreSQL"; }

// One job of many frames: its tasks/s, 0 when it could not run.
double dispatch(const std::string& database, int tasks, int workers, int slots, bool curve) {
  BenchFarm farm(database, workers, slots, curve, false);
  if (!farm.ready) return 0;
  auto client = farm.newClient();
  const int frames = std::max(1, tasks / 100);
  std::ostringstream rib;
  rib << "Format 640 480 1\n";
  for (int f = 1; f <= frames; ++f) rib << "FrameBegin " << f << "\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n";
  ribfarm::v1::JobSubmit job;
  job.set_name("dispatch");
  job.set_rib(rib.str());
  job.set_buckets("10x10");
  job.set_noop(true);
  job.set_out_dir(farm.dir + "/out");

  auto submitted = Clock::now();
  auto reply = client->submit(job);
  if (!reply || !reply->error().empty()) {
    std::fprintf(stderr, "bench_farm_dispatch: submit failed: %s\n", reply ? reply->error().c_str() : "no answer");
    return 0;
  }
  auto accepted = Clock::now();
  int total = 0;
  while (true) {
    auto list = client->jobs();  // every job, without their frames: a small answer
    if (list && list->jobs_size() && list->jobs(0).state() == "done") {
      total = list->jobs(0).tasks_total();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  auto finished = Clock::now();

  const double intake = std::chrono::duration<double>(accepted - submitted).count();
  const double seconds = std::chrono::duration<double>(finished - accepted).count();
  std::printf("dispatch, state %s: %d no-op tasks (%d frames) through %d workers x %d slots%s\n", stateName(database),
              total, frames, workers, slots, curve ? ", CURVE" : "");
  std::printf("  intake (split, store): %.3f s\n", intake);
  std::printf("  dispatched, returned, accepted: %.3f s = %.0f tasks/s (goal >= 10000; Tractor advertises 500)\n",
              seconds, double(total) / seconds);
  return double(total) / seconds;
}

// Many small jobs, each waited for by the client that sent it: jobs/s, 0 when it could not run.
double smallJobs(const std::string& database, int jobs, int clients, int workers, int slots, bool curve) {
  BenchFarm farm(database, workers, slots, curve, !database.empty());
  if (!farm.ready) return 0;
  std::atomic<int> next{0}, failed{0};
  const auto start = Clock::now();
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c)
    threads.emplace_back([&, c] {
      auto client = farm.newClient();
      for (int n; (n = next++) < jobs;) {
        ribfarm::v1::JobSubmit job;
        job.set_name("small-" + std::to_string(n));
        job.set_rib("Format 32 24 1\nFrameBegin 1\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n"
                    "FrameBegin 2\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n");
        job.set_buckets("2x1");
        job.set_noop(true);
        job.set_out_dir(farm.dir + "/out-" + std::to_string(c));
        auto reply = client->submit(job);
        if (!reply || !reply->error().empty()) {
          ++failed;
          continue;
        }
        for (;;) {
          auto list = client->jobs(reply->job_id());
          if (list && list->jobs_size() && list->jobs(0).state() != "queued" && list->jobs(0).state() != "running") {
            if (list->jobs(0).state() != "done") ++failed;
            break;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
      }
    });
  for (auto& t : threads) t.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("small jobs, state %s%s: %d two-frame no-op jobs (4 tasks each) from %d clients through %d workers x %d "
              "slots%s: %.3f s = %.1f jobs/s%s\n",
              stateName(database), database.empty() ? "" : " (leader lease held)", jobs, clients, workers, slots,
              curve ? ", CURVE" : "", seconds, double(jobs) / seconds,
              failed ? (", " + std::to_string(failed.load()) + " not done").c_str() : "");
  return failed ? 0 : double(jobs) / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_farm_dispatch: no-op tasks dispatched per second"};
  int tasks = 20000, workers = 2, slots = 256;
  app.add_option("--tasks", tasks, "tasks (rounded to whole frames of 100 tiles)")->check(CLI::PositiveNumber);
  app.add_option("--workers", workers, "workers (threads of this process)")->check(CLI::PositiveNumber);
  app.add_option("--slots", slots, "tasks each worker takes at once")->check(CLI::PositiveNumber);
  bool curve = false;
  app.add_flag("--curve", curve, "CURVE on every connection (keys made for the run)");
  std::string postgresql;
  app.add_option("--postgresql", postgresql, "the PostgreSQL database to compare with (default: a server of its own; off: none)");
  int jobs = 0, clients = 3;
  app.add_option("--small-jobs", jobs, "many small jobs instead of one large one: how many")->check(CLI::PositiveNumber);
  app.add_option("--clients", clients, "with --small-jobs: clients submitting at once")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const auto run = [&](const std::string& database) {
    return jobs ? smallJobs(database, jobs, clients, workers, slots, curve) : dispatch(database, tasks, workers, slots, curve);
  };
  const char* unit = jobs ? "jobs/s" : "tasks/s";

  const double sqlite = run({});
  if (postgresql == "off") return sqlite > 0 ? 0 : 1;
#ifdef RIBFARM_POSTGRESQL
  std::string why;
  if (postgresql.empty()) {
    ribfarm::test::PostgresServer* server = ribfarm::test::PostgresServer::shared(why);
    if (server) postgresql = server->createDatabase();
  }
  if (postgresql.empty()) {
    std::printf("state on PostgreSQL: not measured (%s)\n", why.c_str());
    return sqlite > 0 ? 0 : 1;
  }
  const double onPostgres = run(postgresql);
  if (sqlite > 0 && onPostgres > 0) std::printf("PostgreSQL / SQLite: %.2f of the %s\n", onPostgres / sqlite, unit);
  return sqlite > 0 && onPostgres > 0 ? 0 : 1;
#else
  std::printf("state on PostgreSQL: not measured (built without libpq)\n");
  return sqlite > 0 ? 0 : 1;
#endif
}

