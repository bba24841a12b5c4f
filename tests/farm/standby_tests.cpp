// Two coordinators on one PostgreSQL database (the test's own server): one leads, the other
// stands by and answers NotLeader; workers and clients given both follow the leader; the
// leader killed mid-job, the standby takes over from the database and the job ends with
// every frame as ribrender makes it, none lost and no task completed twice; a result of the
// old leader's lease is rejected by the new one; the leader cut off from PostgreSQL (its
// server sessions stopped) loses the lead to the standby and the job ends whole; PostgreSQL
// itself killed and restarted, a coordinator leads again and the job ends whole. The lease
// options set how often the leader renews, the row's expiry and how long the leader leads on
// without a renewal, each seen in the row it writes; a worker that left the leader for its
// silence while a standby named it goes back to the leader once it answers.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <zmq.hpp>

#include "proto/Wire.h"
#include "tests/support/farm/FarmHarness.h"
#include "tests/support/farm/RibrenderFrames.h"
#include "tests/support/postgres/PostgresServer.h"

using namespace ribfarm::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace v1 = ribfarm::v1;

namespace {

// A farm of coordinators A and B (ipc endpoints in the scratch directory) on a database of
// their own; workers and the harness's client are given `order` of them.
struct Pair {
  explicit Pair(ribfarm::test::PostgresServer& server, const std::string& order = "a,b") : database(server.createDatabase()) {
    farm.useStateDatabase(database);
    a = "ipc://" + farm.dir() + "/a";
    b = "ipc://" + farm.dir() + "/b";
    farm.useEndpoints(order == "a,b" ? a + "," + b : b + "," + a);
  }
  // The rows of `sql` on the farm's database.
  std::vector<std::string> rows(const std::string& sql) const { return PostgresServer::rows(database, sql); }

  std::string database;
  FarmHarness farm;
  std::string a, b;
};

// One request to the coordinator at `endpoint` alone: its answer within a second (a request
// that reached a standby's endpoint as it closed for its takeover is not answered).
std::optional<v1::Envelope> askOnly(const std::string& endpoint, v1::Envelope request) {
  zmq::context_t context;
  return ribfarm::proto::callCoordinator(context, endpoint, std::move(request), 1s);
}

v1::Envelope statusRequest() {
  v1::Envelope e;
  e.mutable_status();
  return e;
}

// True once the coordinator at `endpoint` answers as the leader (a job list, not NotLeader).
bool leads(const std::string& endpoint) {
  auto answer = askOnly(endpoint, statusRequest());
  return answer && answer->has_jobs();
}

// Every task of the database that completed more than once (its attempts "done"): "TASK|N".
std::vector<std::string> tasksDoneTwice(const Pair& pair) {
  return pair.rows("SELECT task, COUNT(*) FROM attempts WHERE outcome = 'done' GROUP BY task HAVING COUNT(*) > 1");
}

// Frames of the animation the tests' faults strike in the middle of.
constexpr int kFrames = 6;

// Writes the animation (`rib`), submits it (to the scratch directory's "out") as `job` and
// waits until its first frame is done: a job still running when the test's fault strikes.
void submitAnimationAndWaitFirstFrame(FarmHarness& farm, std::string& rib, uint64_t& job) {
  rib = farm.writeFile("anim.rib", animationRib(kFrames, 160, 120, 3));
  job = farm.submit(rib, farm.dir() + "/out");
  ASSERT_NE(job, 0u);
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] {
        auto s = farm.jobStatus(job);
        return s && s->frames_done() >= 1;
      },
      120s));
}

// The job ends done with its `frames` frames as ribrender makes them, every task completed
// once; a failure shows the logs of the coordinators named in `logs`.
void expectJobEndsWholeOnce(Pair& pair, uint64_t job, const std::string& rib, int frames,
                            std::initializer_list<const char*> logs) {
  FarmHarness& farm = pair.farm;
  auto status = farm.waitJob(job, 180s);
  ASSERT_TRUE(status);
  std::string logText;
  for (const char* name : logs) logText += farm.coordinatorLog(name);
  ASSERT_EQ(status->state(), "done") << framesText(*status) << logText;
  EXPECT_EQ(status->frames_done(), frames);  // no frame lost
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", frames);
  EXPECT_EQ(tasksDoneTwice(pair), std::vector<std::string>{});
  // Every task completed, once.
  EXPECT_EQ(pair.rows("SELECT COUNT(*) FROM tasks t WHERE NOT EXISTS (SELECT 1 FROM attempts WHERE task = t.id AND "
                      "outcome = 'done')"),
            std::vector<std::string>{"0"});
}

// `name`'s value on the metrics page of the coordinator whose log is `log` (the port it
// logged last); -1 when there is none.
long metricOf(const std::string& log, const std::string& name) {
  const std::string prefix = "metrics on http://127.0.0.1:";
  const size_t at = log.rfind(prefix);
  if (at == std::string::npos) return -1;
  httplib::Client client("127.0.0.1", std::atoi(log.c_str() + at + prefix.size()));
  auto page = client.Get("/metrics");
  return page && page->status == 200 ? metric(page->body, name) : -1;
}

// The PostgreSQL server processes of the coordinator `pid`'s sessions (their application_name
// is its holder name, "ribfarm HOST:PID:ID").
std::vector<pid_t> sessionsOf(const Pair& pair, pid_t pid) {
  std::vector<pid_t> out;
  for (const std::string& row : pair.rows("SELECT pid FROM pg_stat_activity WHERE application_name LIKE 'ribfarm %:" +
                                          std::to_string(pid) + ":%'"))
    out.push_back(pid_t(std::stol(row)));
  return out;
}

// Frames written more than once in `logs` (the coordinators' logs together): "job J frame F".
std::vector<std::string> framesWrittenTwice(const std::string& logs) {
  std::map<std::string, int> writes;
  std::vector<std::string> twice;
  for (size_t at = logs.find("ribfarm-coordinator: job "); at != std::string::npos;
       at = logs.find("ribfarm-coordinator: job ", at + 1)) {
    const std::string line = logs.substr(at, logs.find('\n', at) - at);
    const size_t written = line.find(" written");
    if (line.find(" frame ") != std::string::npos && written != std::string::npos &&
        ++writes[line.substr(0, written)] == 2)
      twice.push_back(line.substr(0, written));
  }
  return twice;
}

// Sessions of a PostgreSQL server stopped (SIGSTOP) while they live, run again when it ends.
struct StoppedSessions {
  std::vector<pid_t> pids;
  ~StoppedSessions() {
    for (pid_t p : pids) kill(p, SIGCONT);
  }
};

// The lease row's epoch and the seconds until its expiry, on the database's clock.
std::pair<std::string, double> leaseRow(const Pair& pair) {
  const auto rows = pair.rows("SELECT epoch, EXTRACT(EPOCH FROM expires - clock_timestamp()) FROM coordinator_leader");
  if (rows.size() != 1 || rows[0].find('|') == std::string::npos) return {"none", 0};
  return {rows[0].substr(0, rows[0].find('|')), std::stod(rows[0].substr(rows[0].find('|') + 1))};
}

// A worker of the test's own on a DEALER: says hello, takes what comes.
class HandWorker {
 public:
  explicit HandWorker(const std::string& endpoint) : socket_(context_, zmq::socket_type::dealer) {
    socket_.set(zmq::sockopt::linger, 0);
    socket_.connect(endpoint);
    v1::Envelope hello;
    hello.mutable_hello()->set_host("hand-worker");
    hello.mutable_hello()->set_cores(1);
    hello.mutable_hello()->set_slots(1);
    hello.mutable_hello()->set_version("hand");
    send(std::move(hello));
  }
  void send(v1::Envelope e) { ribfarm::proto::sendEnvelope(socket_, std::move(e)); }
  // The first message that `wanted` accepts within `timeout` (heartbeats answered on the way).
  std::optional<v1::Envelope> next(const std::function<bool(const v1::Envelope&)>& wanted, std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
      if (!ribfarm::proto::pollFor(&item, 1, 200ms)) {
        v1::Envelope beat;
        beat.mutable_heartbeat();
        send(std::move(beat));
        continue;
      }
      while (auto in = ribfarm::proto::receiveEnvelope(socket_, false))
        if (wanted(in->envelope)) return in->envelope;
    }
    return std::nullopt;
  }

 private:
  zmq::context_t context_;
  zmq::socket_t socket_;
};

}  // namespace

TEST(Standby, TheSecondCoordinatorStandsByPointsToTheLeaderAndDispatchesNothing) {
  RIBFARM_POSTGRES_OR_SKIP(server);
  Pair pair(*server, "b,a");  // the standby first: workers and the client must move on from it
  FarmHarness& farm = pair.farm;
  const pid_t a = farm.startCoordinatorAt(pair.a, "a", {"--metrics-port", "0"});
  farm.startCoordinatorAt(pair.b, "b", {"--metrics-port", "0"});
  ASSERT_NE(farm.coordinatorLog("b").find("listening on " + pair.b + " as a standby"), std::string::npos)
      << farm.coordinatorLog("b");

  auto answer = askOnly(pair.b, statusRequest());
  ASSERT_TRUE(answer);
  ASSERT_TRUE(answer->has_not_leader()) << answer->DebugString();
  EXPECT_EQ(answer->not_leader().leader(), pair.a);
  EXPECT_EQ(answer->not_leader().reason(), "this coordinator is a standby; the leader is " + pair.a);

  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s)) << farm.coordinatorLog("a");
  const std::string rib = farm.writeFile("anim.rib", animationRib(3, 96, 72, 2));
  const uint64_t job = farm.submit(rib, farm.dir() + "/out");
  ASSERT_NE(job, 0u);
  auto status = farm.waitJob(job, 120s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 3);

  // The worker went from B to A; B took no worker, no job, and wrote nothing.
  const std::string aLog = farm.coordinatorLog("a"), bLog = farm.coordinatorLog("b");
  EXPECT_NE(farm.coordinatorLog("worker-0").find("coordinator " + pair.b + " stands by"), std::string::npos)
      << farm.coordinatorLog("worker-0");
  EXPECT_NE(aLog.find(") joined"), std::string::npos) << aLog;
  EXPECT_EQ(bLog.find("joined"), std::string::npos) << bLog;
  EXPECT_EQ(bLog.find("job "), std::string::npos) << bLog;
  EXPECT_EQ(pair.rows("SELECT epoch FROM coordinator_leader"), std::vector<std::string>{"1"});
  EXPECT_EQ(metricOf(aLog, "ribfarm_leader"), 1);
  EXPECT_EQ(metricOf(aLog, "ribfarm_leader_epoch"), 1);
  EXPECT_EQ(metricOf(bLog, "ribfarm_leader"), 0);
  EXPECT_EQ(metricOf(bLog, "ribfarm_tasks_dispatched_total"), 0);

  // A leader stopped with SIGTERM gives the lease up: the standby leads at its next look.
  ASSERT_EQ(kill(a, SIGTERM), 0);
  int exitStatus = -1;
  ASSERT_EQ(waitpid(a, &exitStatus, 0), a);
  EXPECT_TRUE(WIFEXITED(exitStatus) && WEXITSTATUS(exitStatus) == 0) << exitStatus;
  const auto stopped = std::chrono::steady_clock::now();
  ASSERT_TRUE(FarmHarness::waitFor([&] { return leads(pair.b); }, 10s)) << farm.coordinatorLog("b");
  std::printf("B led %.1f s after A stopped\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count());
  EXPECT_NE(farm.coordinatorLog("b").find("took the leader lease (epoch 2)"), std::string::npos);
}

TEST(Standby, TheLeaderKilledMidJobTheStandbyLeadsAndTheJobEndsWholeOnce) {
  RIBFARM_POSTGRES_OR_SKIP(server);
  Pair pair(*server);
  FarmHarness& farm = pair.farm;
  const pid_t a = farm.startCoordinatorAt(pair.a, "a");
  farm.startCoordinatorAt(pair.b, "b", {"--metrics-port", "0"});
  farm.startWorker();
  farm.startWorker();
  // Given B alone: B sends it to A, and once A is gone it goes back to B.
  farm.startWorkerAt(pair.b);
  ASSERT_TRUE(farm.waitWorkers(3, 30s)) << farm.coordinatorLog("a");
  std::string rib;
  uint64_t job = 0;
  ASSERT_NO_FATAL_FAILURE(submitAnimationAndWaitFirstFrame(farm, rib, job));
  auto before = farm.jobStatus(job);
  ASSERT_TRUE(before);
  ASSERT_LT(before->frames_done(), kFrames) << "the job ended before the kill: nothing was taken over";

  FarmHarness::killNow(a);
  const auto killed = std::chrono::steady_clock::now();
  const auto since = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count(); };
  double took = -1;
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] {
        if (took < 0 && farm.coordinatorLog("b").find("took the leader lease") != std::string::npos) took = since();
        return leads(pair.b);
      },
      10s))
      << "B did not lead within 10 s of the kill\n" << farm.coordinatorLog("b");
  std::printf("B took the lease %.1f s and answered as the leader %.1f s after A was killed\n", took, since());

  ASSERT_NO_FATAL_FAILURE(expectJobEndsWholeOnce(pair, job, rib, kFrames, {"b"}));

  // The worker given B alone is B's again.
  EXPECT_TRUE(farm.waitWorkers(3, 30s)) << farm.coordinatorLog("worker-2");
  EXPECT_NE(farm.coordinatorLog("worker-2").find("coordinator " + pair.b + " stands by"), std::string::npos);
  const std::string bLog = farm.coordinatorLog("b");
  EXPECT_EQ(framesWrittenTwice(farm.coordinatorLog("a") + bLog), std::vector<std::string>{});
  EXPECT_NE(bLog.find("took the leader lease (epoch 2) from ribfarm "), std::string::npos) << bLog;
  EXPECT_NE(bLog.find("restored 1 unfinished job(s)"), std::string::npos) << bLog;
  EXPECT_EQ(pair.rows("SELECT epoch FROM coordinator_leader"), std::vector<std::string>{"2"});
  EXPECT_EQ(metricOf(bLog, "ribfarm_leader"), 1);
  EXPECT_EQ(metricOf(bLog, "ribfarm_takeovers_total"), 1);
}

TEST(Standby, AResultOfTheOldLeadersLeaseIsRejectedByTheNewLeader) {
  RIBFARM_POSTGRES_OR_SKIP(server);
  Pair pair(*server);
  FarmHarness& farm = pair.farm;
  const pid_t a = farm.startCoordinatorAt(pair.a, "a");
  farm.startCoordinatorAt(pair.b, "b");
  const std::string rib = farm.writeFile("one.rib", animationRib(1, 64, 48, 1));
  HandWorker old(pair.a);
  const uint64_t job = farm.submit(rib, farm.dir() + "/out", "1x1");
  ASSERT_NE(job, 0u);
  auto offer = old.next([](const v1::Envelope& e) { return e.has_offer(); }, 30s);
  ASSERT_TRUE(offer) << farm.coordinatorLog("a");

  FarmHarness::killNow(a);
  ASSERT_TRUE(FarmHarness::waitFor([&] { return leads(pair.b); }, 10s)) << farm.coordinatorLog("b");
  // The old lease's result, its secret and all, to the new leader: not a lease it gave.
  HandWorker late(pair.b);
  ASSERT_TRUE(late.next([](const v1::Envelope& e) { return e.has_heartbeat(); }, 10s));
  v1::Envelope result;
  v1::TaskResult* r = result.mutable_result();
  r->set_task_id(offer->offer().task_id());
  r->set_lease_id(offer->offer().lease_id());
  r->set_fencing_token(offer->offer().fencing_token());
  r->set_lease_token(offer->offer().lease_token());
  r->set_ok(true);
  late.send(std::move(result));
  auto verdict = late.next([](const v1::Envelope& e) { return e.has_verdict(); }, 10s);
  ASSERT_TRUE(verdict) << farm.coordinatorLog("b");
  EXPECT_FALSE(verdict->verdict().accepted());
  const std::string bLog = farm.coordinatorLog("b");
  const size_t rejected = bLog.find("rejected a result from worker hand-worker (");
  ASSERT_NE(rejected, std::string::npos) << bLog;
  EXPECT_NE(bLog.find("for task " + std::to_string(offer->offer().task_id()) + ": ", rejected), std::string::npos) << bLog;

  // A real worker renders the task again: it completes once, with ribrender's pixels.
  farm.startWorker();
  auto status = farm.waitJob(job, 120s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 1);
  EXPECT_EQ(tasksDoneTwice(pair), std::vector<std::string>{});
  // The old leader's attempt is lost, not done; one attempt of the new leader's is done (the
  // hand worker's lease of it, never answered, was lost with its silence).
  const auto attempts = pair.rows("SELECT lease, outcome FROM attempts ORDER BY lease");
  ASSERT_GE(attempts.size(), 2u);
  EXPECT_EQ(attempts[0], std::to_string(offer->offer().lease_id()) + "|lost");
  EXPECT_EQ(pair.rows("SELECT COUNT(*) FROM attempts WHERE outcome = 'done'"), std::vector<std::string>{"1"});
  EXPECT_EQ(pair.rows("SELECT COUNT(*) FROM attempts WHERE outcome = 'done' AND lease <= " +
                      std::to_string(offer->offer().lease_id())),
            std::vector<std::string>{"0"});
}

// A leader whose database stops answering (its server sessions SIGSTOPped: its statements
// hang as over a link gone dead, while the standby's sessions work) loses the lead: the
// standby takes the lease once it lapses and ends the old leader's sessions, which roll back
// whatever turn they were in once they run again; the job ends whole, each task done once.
TEST(Standby, TheLeaderCutOffFromPostgresqlLosesTheLeadToTheStandby) {
  RIBFARM_POSTGRES_OR_SKIP(server);
  Pair pair(*server);
  FarmHarness& farm = pair.farm;
  const pid_t a = farm.startCoordinatorAt(pair.a, "a");
  farm.startCoordinatorAt(pair.b, "b");
  farm.startWorker();
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(2, 30s)) << farm.coordinatorLog("a");
  std::string rib;
  uint64_t job = 0;
  ASSERT_NO_FATAL_FAILURE(submitAnimationAndWaitFirstFrame(farm, rib, job));
  const std::vector<pid_t> sessions = sessionsOf(pair, a);
  ASSERT_EQ(sessions.size(), 2u) << "the lease's session and the state's";
  for (pid_t p : sessions) ASSERT_EQ(kill(p, SIGSTOP), 0);
  const auto cut = std::chrono::steady_clock::now();
  const auto took = [&] { return farm.coordinatorLog("b").find("took the leader lease (epoch 2)") != std::string::npos; };
  // B takes the lease while A's sessions are stopped, unless one stopped inside A's commit
  // (holding the lease row's share lock) or inside a lock of the server's own: then once
  // they run again and B's pg_terminate_backend ends them.
  if (FarmHarness::waitFor(took, 15s))
    std::printf("B took the lease %.1f s after A's sessions stopped\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - cut).count());
  else
    std::printf("B did not take the lease while A's sessions were stopped (they held a lock)\n");
  for (pid_t p : sessions) kill(p, SIGCONT);  // they find B's pg_terminate_backend waiting
  ASSERT_TRUE(FarmHarness::waitFor(took, 30s)) << farm.coordinatorLog("b");
  ASSERT_TRUE(FarmHarness::waitFor([&] { return leads(pair.b); }, 30s)) << farm.coordinatorLog("b");
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] { return farm.coordinatorLog("a").find("stops leading") != std::string::npos; }, 30s))
      << farm.coordinatorLog("a");

  ASSERT_NO_FATAL_FAILURE(expectJobEndsWholeOnce(pair, job, rib, kFrames, {"b"}));
  EXPECT_FALSE(leads(pair.a)) << farm.coordinatorLog("a");
}

TEST(Standby, PostgresqlKilledMidJobAndRestartedACoordinatorLeadsAgainAndTheJobEndsWhole) {
  std::string why;
  std::unique_ptr<PostgresServer> server = PostgresServer::startOwn(why);  // this test stops it
  if (!server) GTEST_SKIP() << why;
  Pair pair(*server);
  FarmHarness& farm = pair.farm;
  farm.startCoordinatorAt(pair.a, "a");
  farm.startCoordinatorAt(pair.b, "b");
  farm.startWorker();
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(2, 30s)) << farm.coordinatorLog("a");
  std::string rib;
  uint64_t job = 0;
  ASSERT_NO_FATAL_FAILURE(submitAnimationAndWaitFirstFrame(farm, rib, job));
  ASSERT_EQ(server->kill(), "");
  // The leader cannot renew its lease: it stops leading within the renew deadline.
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] { return farm.coordinatorLog("a").find("stops leading") != std::string::npos; }, 30s))
      << farm.coordinatorLog("a");
  std::printf("A stopped leading %.1f s after PostgreSQL was killed\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count());
  EXPECT_FALSE(leads(pair.a) || leads(pair.b)) << "a coordinator leads with no database";
  ASSERT_EQ(server->restart(), "");
  const auto restarted = std::chrono::steady_clock::now();
  ASSERT_TRUE(FarmHarness::waitFor([&] { return leads(pair.a) || leads(pair.b); }, 30s))
      << farm.coordinatorLog("a") << farm.coordinatorLog("b");
  std::printf("a coordinator led %.1f s after PostgreSQL was back\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - restarted).count());

  ASSERT_NO_FATAL_FAILURE(expectJobEndsWholeOnce(pair, job, rib, kFrames, {"a", "b"}));
}

// The leader's --lease-* options (renew every 2 s, a row that holds 16 s, leading 12 s after
// a renewal; the defaults are 1, 5 and 3), seen in the lease row it writes: two renewals at
// least 2 s apart on the database's clock, a row that holds longer than a default one can;
// its lease session stopped, it stops leading with the row still its own and unexpired, about
// lead before the expiry; the standby, on the default options, leads once the row lapses.
TEST(Standby, TheLeaseOptionsSetTheRenewalsTheRowsExpiryAndHowLongTheLeaderLeadsOn) {
  RIBFARM_POSTGRES_OR_SKIP(server);
  Pair pair(*server);
  FarmHarness& farm = pair.farm;
  const pid_t a = farm.startCoordinatorAt(
      pair.a, "a", {"--lease-renew-seconds", "2", "--lease-expiry-seconds", "16", "--lease-lead-seconds", "12"});
  farm.startCoordinatorAt(pair.b, "b");
  ASSERT_TRUE(FarmHarness::waitFor([&] { return leads(pair.a); }, 30s)) << farm.coordinatorLog("a");

  // Renewals: the expiry moves by the time between them (the database's clock at each).
  const auto expiry = [&] {
    const auto rows = pair.rows("SELECT EXTRACT(EPOCH FROM expires) FROM coordinator_leader WHERE epoch = 1");
    return rows.size() == 1 && rows[0].rfind("error", 0) != 0 ? std::stod(rows[0]) : 0.0;
  };
  std::vector<double> expiries{expiry()};
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] {
        const double e = expiry();
        if (e != expiries.back()) expiries.push_back(e);
        return expiries.size() >= 3;
      },
      30s));
  EXPECT_GE(expiries[2] - expiries[1], 1.5) << "renewals every 2 s";
  const auto [epoch, left] = leaseRow(pair);
  std::printf("renewals %.2f s apart; the row held %.1f s more when read\n", expiries[2] - expiries[1], left);
  EXPECT_EQ(epoch, "1");
  EXPECT_GT(left, 5.0) << "a row renewed at most 2 s ago holds 16 s";
  EXPECT_LE(left, 16.0);

  // A's lease session stopped (between its statements: one stopped inside its UPDATE would
  // hold the row's lock); its state's session goes on.
  StoppedSessions stopped;
  for (int tries = 0; stopped.pids.empty() && tries < 20; ++tries) {
    const auto lease = pair.rows("SELECT pid FROM pg_stat_activity WHERE application_name LIKE 'ribfarm %:" +
                                 std::to_string(a) + ":%' AND query LIKE 'UPDATE coordinator_leader SET expires%'");
    ASSERT_EQ(lease.size(), 1u) << "the lease's session";
    const pid_t p = pid_t(std::stol(lease[0]));
    ASSERT_EQ(kill(p, SIGSTOP), 0);
    if (pair.rows("SELECT state FROM pg_stat_activity WHERE pid = " + lease[0]) == std::vector<std::string>{"idle"})
      stopped.pids.push_back(p);
    else
      kill(p, SIGCONT);
  }
  ASSERT_EQ(stopped.pids.size(), 1u) << "the lease's session was never idle";
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] { return farm.coordinatorLog("a").find("stops leading (epoch 1)") != std::string::npos; }, 60s))
      << farm.coordinatorLog("a");
  const auto [stillEpoch, leftAtStop] = leaseRow(pair);
  std::printf("A stopped leading with its row %.1f s from its expiry\n", leftAtStop);
  EXPECT_EQ(stillEpoch, "1");
  EXPECT_GT(leftAtStop, 0.0) << "A stopped leading before its row lapsed";
  EXPECT_LE(leftAtStop, 16.0 - 12.0 + 1.0) << "A led on about 12 s after its last renewal";
  auto standby = askOnly(pair.b, statusRequest());
  ASSERT_TRUE(standby);
  EXPECT_TRUE(standby->has_not_leader()) << "B leads before A's row lapsed";

  ASSERT_TRUE(FarmHarness::waitFor([&] { return leads(pair.b); }, 30s)) << farm.coordinatorLog("b");
  const auto [bEpoch, bLeft] = leaseRow(pair);
  EXPECT_EQ(bEpoch, "2");
  EXPECT_LE(bLeft, 5.0) << "B's row, on the default options";
}

// A worker given "a,b" that finds the leader silent (stopped) leaves it for the standby,
// which names that leader; once the leader answers again the worker joins it. The leader's
// lease outlasts its stop, so the standby keeps naming it.
TEST(Standby, AWorkerThatLeftTheSilentLeaderForAStandbyNamingItJoinsItOnceItAnswers) {
  RIBFARM_POSTGRES_OR_SKIP(server);
  Pair pair(*server);
  FarmHarness& farm = pair.farm;
  const pid_t a = farm.startCoordinatorAt(pair.a, "a", {"--lease-expiry-seconds", "120", "--lease-lead-seconds", "110"});
  farm.startCoordinatorAt(pair.b, "b");
  ASSERT_TRUE(FarmHarness::waitFor([&] { return leads(pair.a); }, 30s)) << farm.coordinatorLog("a");
  ASSERT_EQ(kill(a, SIGSTOP), 0);
  struct Resume {
    pid_t pid;
    ~Resume() { kill(pid, SIGCONT); }
  } resume{a};
  farm.startWorker();
  const auto standbyAnswered = [&] {
    return farm.coordinatorLog("worker-0").find("coordinator " + pair.b + " stands by") != std::string::npos;
  };
  ASSERT_TRUE(FarmHarness::waitFor(standbyAnswered, 30s)) << farm.coordinatorLog("worker-0");
  ASSERT_EQ(kill(a, SIGCONT), 0);
  ASSERT_TRUE(farm.waitWorkers(1, 30s)) << farm.coordinatorLog("worker-0");
  EXPECT_TRUE(leads(pair.a));
  EXPECT_NE(farm.coordinatorLog("a").find(") joined"), std::string::npos) << farm.coordinatorLog("a");
}
