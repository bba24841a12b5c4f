#include "server/LeaderLease.h"

#include <libpq-fe.h>
#include <unistd.h>

#include "farm/BlobHash.h"
#include "proto/SecureRandom.h"
#include "server/PostgresConnection.h"

namespace ribfarm::server {

namespace {

// Keeps two coordinators starting at once from making the table twice ("ribg").
constexpr const char* kMakeTableLock = "1919508071";
constexpr auto kPoll = std::chrono::milliseconds(100);  // how often the thread looks at stop_

// host:pid:random, within the 63 bytes of an application_name.
std::string holderName() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return "ribfarm " + std::string(host).substr(0, 32) + ":" + std::to_string(getpid()) + ":" +
         farm::hexOf(proto::randomBytes(4));
}

std::string millisecondsText(std::chrono::milliseconds t) { return std::to_string(t.count()); }

}  // namespace

LeaderLease::LeaderLease(std::string conninfo, std::string endpoint, std::function<void(const std::string&)> log,
                         LeaseTimings timings)
    : conninfo_(std::move(conninfo)),
      endpoint_(std::move(endpoint)),
      holder_(holderName()),
      log_(std::move(log)),
      timings_(timings) {
  thread_ = std::thread([this] { watch(); });
}

LeaderLease::~LeaderLease() {
  stop_ = true;
  thread_.join();
  if (conn_) PQfinish(conn_);
}

std::string LeaderLease::leader() const {
  std::lock_guard lock(mutex_);
  return leader_;
}

void LeaderLease::problem(const std::string& why) {
  if (why == lastProblem_) return;
  lastProblem_ = why;
  log_("leader lease: " + why);
}

std::optional<LeaderLease::Rows> LeaderLease::query(const std::string& sql, const std::vector<std::string>& params,
                                                    std::string* sqlState) {
  std::vector<const char*> values;
  for (const std::string& p : params) values.push_back(p.c_str());
  PGresult* r = PQexecParams(conn_, sql.c_str(), int(values.size()), nullptr, values.data(), nullptr, nullptr, 0);
  const ExecStatusType status = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
    const char* field = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
    const std::string state = field ? field : "";
    if (sqlState) *sqlState = state;
    std::string why = r ? PQresultErrorMessage(r) : PQerrorMessage(conn_);
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    PQclear(r);
    // A lock not granted in time is the protocol's, not a problem to report.
    if (state != "55P03") problem(postgresName(conn_) + ": " + why);
    return std::nullopt;
  }
  Rows rows;
  for (int i = 0; i < PQntuples(r); ++i) {
    rows.emplace_back();
    for (int c = 0; c < PQnfields(r); ++c) rows.back().emplace_back(PQgetvalue(r, i, c));
  }
  PQclear(r);
  return rows;
}

bool LeaderLease::connected() {
  if (conn_ && PQstatus(conn_) == CONNECTION_OK) return true;
  if (conn_) PQfinish(conn_);
  conn_ = connectPostgres(conninfo_, holder_).release();
  if (PQstatus(conn_) != CONNECTION_OK) {
    std::string why = PQerrorMessage(conn_);
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    problem(postgresName(conn_) + ": connect: " + why);
    return false;
  }
  PQsetNoticeProcessor(conn_, [](void*, const char*) {}, nullptr);
  makeTable();
  return PQstatus(conn_) == CONNECTION_OK;
}

void LeaderLease::makeTable() {
  // One row, id 1; an empty holder and an expiry long past: nobody leads yet.
  const std::string sql = std::string("BEGIN; SELECT pg_advisory_xact_lock(") + kMakeTableLock +
                          "); CREATE TABLE IF NOT EXISTS coordinator_leader(id INTEGER PRIMARY KEY CHECK (id = 1), "
                          "holder TEXT NOT NULL, endpoint TEXT NOT NULL, epoch BIGINT NOT NULL, expires TIMESTAMPTZ NOT "
                          "NULL); INSERT INTO coordinator_leader VALUES (1, '', '', 0, '-infinity') ON CONFLICT DO "
                          "NOTHING; COMMIT";
  PGresult* r = PQexec(conn_, sql.c_str());
  const bool ok = r && PQresultStatus(r) == PGRES_COMMAND_OK;
  if (!ok) problem(postgresName(conn_) + ": making the table coordinator_leader: " + PQerrorMessage(conn_));
  PQclear(r);
  if (!ok) PQclear(PQexec(conn_, "ROLLBACK"));
}

void LeaderLease::watch() {
  auto next = Clock::now();
  while (!stop_) {
    if (Clock::now() < next) {
      std::this_thread::sleep_for(kPoll);
      continue;
    }
    next = Clock::now() + (epoch_.load() ? timings_.renewEvery : kStandbyLook);
    if (const uint64_t given = releasing_.exchange(0); given && connected()) release(given);
    const uint64_t held = epoch_.load();
    if (held && Clock::now().time_since_epoch().count() >= leadsUntil_.load()) {
      // Not renewed in time: whatever the row says now, this coordinator stops leading; the
      // lease is taken again (a new epoch, the state loaded again) once it may be.
      epoch_ = 0;
      log_("lost the leader lease (epoch " + std::to_string(held) + "): not renewed for " + secondsText(timings_.lead) +
           " s; standing by");
      continue;
    }
    if (connected()) {
      if (held) renew();
      else if (Clock::now() >= notBefore_.load()) tryTake();
    }
    looked_ = true;
  }
  for (const uint64_t held : {epoch_.exchange(0), releasing_.exchange(0)})
    if (held && conn_ && PQstatus(conn_) == CONNECTION_OK) release(held);
}

void LeaderLease::renew() {
  const uint64_t held = epoch_.load();
  const auto sent = Clock::now();
  auto rows = query("UPDATE coordinator_leader SET expires = clock_timestamp() + $1::integer * interval '1 millisecond' WHERE id = 1 AND "
                    "holder = $2 AND epoch = $3 RETURNING epoch",
                    {millisecondsText(timings_.expiry), holder_, std::to_string(held)});
  if (!rows) return;  // tried again in a second; leading ends at the deadline
  if (rows->empty()) {
    epoch_ = 0;
    log_("lost the leader lease (epoch " + std::to_string(held) + "): another coordinator holds it; standing by");
    return;
  }
  lastProblem_.clear();
  leadsUntil_ = (sent + timings_.lead).time_since_epoch().count();
}

void LeaderLease::tryTake() {
  // A plain read first: a standby that looks every second never waits on the leader's locks.
  auto seen = query("SELECT holder, endpoint, epoch, expires > now() FROM coordinator_leader WHERE id = 1");
  if (!seen || seen->size() != 1) return;
  if ((*seen)[0][3] == "t" && (*seen)[0][0] != holder_) {
    lastProblem_.clear();
    const uint64_t epoch = std::stoull((*seen)[0][2]);
    {
      std::lock_guard lock(mutex_);
      leader_ = (*seen)[0][1];
    }
    if (seenEpoch_ != epoch) log_("standby: " + (*seen)[0][0] + " leads (epoch " + std::to_string(epoch) + ", " + (*seen)[0][1] + ")");
    seenEpoch_ = epoch;
    return;
  }
  {
    std::lock_guard lock(mutex_);
    leader_.clear();  // lapsed: none leads until this one or another takes it
  }
  std::string state;
  if (!query("BEGIN")) return;
  // Waits for a turn of the old leader in progress (its share lock), a second at most.
  auto row = query("SET LOCAL lock_timeout = '1s'").has_value()
                 ? query("SELECT holder, epoch, expires > now() FROM coordinator_leader WHERE id = 1 FOR UPDATE", {},
                         &state)
                 : std::nullopt;
  if (!row || row->size() != 1 || ((*row)[0][2] == "t" && (*row)[0][0] != holder_)) {
    query("ROLLBACK");
    if (state == "55P03" && !(*seen)[0][0].empty() && (*seen)[0][0] != holder_)
      // The old holder is stalled inside a turn with its lease lapsed: its sessions are
      // ended, which rolls the turn back; the next look takes the lease.
      query("SELECT pg_terminate_backend(pid) FROM pg_stat_activity WHERE application_name = $1 AND datname = "
            "current_database()",
            {(*seen)[0][0]});
    return;
  }
  const std::string oldHolder = (*row)[0][0];
  const uint64_t oldEpoch = std::stoull((*row)[0][1]);
  const auto sent = Clock::now();
  auto taken = query("UPDATE coordinator_leader SET holder = $1, endpoint = $2, epoch = epoch + 1, expires = clock_timestamp() + $3::integer * "
                     "interval '1 millisecond' WHERE id = 1 RETURNING epoch",
                     {holder_, endpoint_, millisecondsText(timings_.expiry)});
  if (!taken || taken->size() != 1 || !query("COMMIT")) {
    query("ROLLBACK");
    return;
  }
  const uint64_t epoch = std::stoull((*taken)[0][0]);
  if (!oldHolder.empty() && oldHolder != holder_) {
    ++takeovers_;
    // A stalled or cut-off old leader's sessions: their open transactions go, with their locks.
    query("SELECT pg_terminate_backend(pid) FROM pg_stat_activity WHERE application_name = $1 AND datname = "
          "current_database()",
          {oldHolder});
  }
  {
    std::lock_guard lock(mutex_);
    leader_ = endpoint_;
  }
  lastProblem_.clear();
  seenEpoch_ = epoch;
  leadsUntil_ = (sent + timings_.lead).time_since_epoch().count();
  epoch_ = epoch;
  log_("took the leader lease (epoch " + std::to_string(epoch) + ")" +
       (oldHolder.empty() || oldHolder == holder_ ? std::string()
                                                  : " from " + oldHolder + ", whose lease (epoch " +
                                                        std::to_string(oldEpoch) + ") had lapsed"));
}

void LeaderLease::release(uint64_t epoch) {
  query("UPDATE coordinator_leader SET expires = '-infinity' WHERE id = 1 AND holder = $1 AND epoch = $2",
        {holder_, std::to_string(epoch)});
}

void LeaderLease::stepDown(uint64_t epoch) {
  uint64_t held = epoch;
  if (!epoch_.compare_exchange_strong(held, 0)) return;
  // The watch thread gives the row up at its next look (it owns the connection), and leaves
  // the others a lease's time to take it before trying again itself.
  notBefore_ = Clock::now() + timings_.expiry;
  releasing_ = epoch;
}

}  // namespace ribfarm::server
