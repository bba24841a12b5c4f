#include "server/PostgresStateDatabase.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include "farm/StorageFault.h"
#include "server/StateSchema.h"

namespace ribfarm::server {

namespace {

constexpr unsigned kByteaOid = 17;  // pg_type's oid of bytea, fixed since PostgreSQL 7
// The advisory lock's key that keeps a second coordinator off the database ("ribf"); a
// macro, to stay part of the SQL literals.
#define RIBFARM_COORDINATOR_LOCK "1919508070"
// A coordinator killed a moment ago holds the lock until its server process sees the
// connection closed: a restart waits this long for it.
constexpr auto kLockWait = std::chrono::seconds(5);

// Results a transaction leaves unread at most. The server holds them (a few bytes each)
// while the coordinator sends, so a turn of thousands of statements never fills both ends'
// socket buffers at once (libpq's warning about pipelines on a blocking connection).
constexpr size_t kPipelineDepth = 256;

// A statement's parameters as libpq takes them: numbers and states as text, bytes as they
// are (binary: bytea's text form would read backslashes as escapes).
struct Parameters {
  explicit Parameters(std::initializer_list<StateValue> params)
      : texts(params.size()), values(params.size()), lengths(params.size()), formats(params.size()) {
    size_t n = 0;
    for (const StateValue& v : params) {
      if (const auto* i = std::get_if<int64_t>(&v)) {
        texts[n] = std::to_string(*i);
      } else if (const auto* d = std::get_if<double>(&v)) {
        char buffer[32];
        texts[n].assign(buffer, std::to_chars(buffer, buffer + sizeof buffer, *d).ptr);  // the shortest exact form
      } else if (const auto* b = std::get_if<std::string_view>(&v)) {
        values[n] = b->data() ? b->data() : "";
        lengths[n] = int(b->size());
        formats[n] = 1;
      } else {
        values[n] = std::get<StateText>(v).text;
      }
      if (!values[n]) values[n] = texts[n].c_str();
      ++n;
    }
  }
  int count() const { return int(values.size()); }

  std::vector<std::string> texts;
  std::vector<const char*> values;
  std::vector<int> lengths, formats;
};

class PostgresRow final : public StateRow {
 public:
  PostgresRow(const PGresult* result, int row) : result_(result), row_(row) {}
  int64_t integer(int column) const override { return std::strtoll(PQgetvalue(result_, row_, column), nullptr, 10); }
  double real(int column) const override { return std::strtod(PQgetvalue(result_, row_, column), nullptr); }
  std::string bytes(int column) const override {
    const char* value = PQgetvalue(result_, row_, column);
    if (PQftype(result_, column) != kByteaOid) return {value, size_t(PQgetlength(result_, row_, column))};
    size_t size = 0;
    unsigned char* raw = PQunescapeBytea(reinterpret_cast<const unsigned char*>(value), &size);
    if (!raw) throw std::bad_alloc();
    std::string out(reinterpret_cast<const char*>(raw), size);
    PQfreemem(raw);
    return out;
  }

 private:
  const PGresult* result_;
  int row_;
};

std::string trimmed(const char* message) {
  std::string s = message ? message : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "no reason given" : s;
}

}  // namespace

PostgresStateDatabase::PostgresStateDatabase(const std::string& conninfo, const std::string& session)
    : connection_(connectPostgres(conninfo, session)), conn_(connection_.get()) {
  name_ = postgresName(conn_);
  if (PQstatus(conn_) != CONNECTION_OK) fail("connect");
  // "already exists, skipping" and the like: the schema is made on every start.
  PQsetNoticeProcessor(conn_, [](void*, const char*) {}, nullptr);
  lock();
  exec("BEGIN");
  for (const StateTable& t : stateTables(kPostgresDialect)) exec(t.create);
  exec(otherTables(kPostgresDialect));
  exec(stateIndexes());
  exec("COMMIT");
}

void PostgresStateDatabase::fail(const std::string& what, const PGresult* result) {
  const char* why = result ? PQresultErrorMessage(result) : nullptr;
  throw farm::StorageFault("state database " + name_ + ": " + what + ": " +
                           trimmed(why && *why ? why : PQerrorMessage(conn_)));
}

void PostgresStateDatabase::exec(const std::string& sql) {
  const Result r(PQexec(conn_, sql.c_str()), PQclear);
  const ExecStatusType status = r ? PQresultStatus(r.get()) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) fail(sql, r.get());
}

void PostgresStateDatabase::lock() {
  const auto until = std::chrono::steady_clock::now() + kLockWait;
  for (;;) {
    bool locked = false;
    run("SELECT pg_try_advisory_lock(" RIBFARM_COORDINATOR_LOCK ")", {},
        [&](const StateRow& row) { locked = row.bytes(0) == "t"; });
    if (locked) return;
    if (std::chrono::steady_clock::now() >= until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::string holder;
  run("SELECT l.pid, COALESCE(host(a.client_addr), 'local') FROM pg_locks l JOIN pg_stat_activity a ON a.pid=l.pid "
      "WHERE l.locktype='advisory' AND l.granted AND l.objid=" RIBFARM_COORDINATOR_LOCK " AND l.database=(SELECT oid FROM "
      "pg_database WHERE datname=current_database())",
      {}, [&](const StateRow& row) { holder = " (its server process " + row.bytes(0) + ", client " + row.bytes(1) + ")"; });
  throw farm::StorageFault("state database " + name_ + " is in use by another coordinator" + holder +
                           "; stop it or give this one another database");
}

void PostgresStateDatabase::reconnectIfLost() {
  // Within a transaction the statement fails instead: what the turn did so far is gone.
  if (inTransaction_ || PQstatus(conn_) == CONNECTION_OK) return;
  PQreset(conn_);
  if (PQstatus(conn_) != CONNECTION_OK) fail("connect again");
  prepared_.clear();  // they went with the old connection
  lock();
}

void PostgresStateDatabase::begin() {
  reconnectIfLost();
  if (PQenterPipelineMode(conn_) != 1) fail("BEGIN (pipeline mode)");
  inTransaction_ = true;
  sendCommand("BEGIN");
}

void PostgresStateDatabase::sendCommand(const char* sql) {
  if (PQsendQueryParams(conn_, sql, 0, nullptr, nullptr, nullptr, nullptr, 0) != 1) fail(sql);
  sent_.push_back({sql, nullptr});
}

void PostgresStateDatabase::flushRequest() {
  if (PQsendFlushRequest(conn_) != 1 || PQflush(conn_) != 0) fail(sent_.back().sql);  // the caller's
}

PostgresStateDatabase::Result PostgresStateDatabase::nextResult() {
  const Sent sent = sent_.front();
  sent_.pop_front();
  Result r(PQgetResult(conn_), PQclear);
  const ExecStatusType status = r ? PQresultStatus(r.get()) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
    // A statement's failure aborts the ones after it: the fault names it. A lost connection
    // loses all in flight: the fault names the caller's, the last sent, as it would unpipelined.
    const char* severity = r ? PQresultErrorField(r.get(), PG_DIAG_SEVERITY_NONLOCALIZED) : nullptr;
    const bool lost = (!r || PQstatus(conn_) != CONNECTION_OK || (severity && std::strcmp(severity, "FATAL") == 0) ||
                       (severity && std::strcmp(severity, "PANIC") == 0)) &&
                      !sent_.empty();
    fail(lost ? sent_.back().sql : sent.sql, r.get());
  }
  PQclear(PQgetResult(conn_));  // the null that ends each statement's results in a pipeline
  if (sent.preparing) unconfirmed_.erase(std::find(unconfirmed_.begin(), unconfirmed_.end(), sent.preparing));
  return r;
}

void PostgresStateDatabase::readResults(size_t keep) {
  while (sent_.size() > keep) nextResult();
}

void PostgresStateDatabase::commit() {
  try {
    sendCommand("COMMIT");
    if (PQpipelineSync(conn_) != 1) fail("COMMIT");
    readResults(1);
    // A transaction a failed statement aborted answers COMMIT with ROLLBACK.
    const Result r = nextResult();
    if (std::strcmp(PQcmdStatus(r.get()), "COMMIT") != 0) fail("COMMIT", r.get());
    const Result sync(PQgetResult(conn_), PQclear);
    if (!sync || PQresultStatus(sync.get()) != PGRES_PIPELINE_SYNC) fail("COMMIT", sync.get());
    if (PQexitPipelineMode(conn_) != 1) fail("COMMIT (pipeline mode)");
    inTransaction_ = false;
  } catch (...) {
    rollback();
    throw;
  }
}

void PostgresStateDatabase::rollback() noexcept {
  inTransaction_ = false;
  for (const char* sql : unconfirmed_) prepared_.erase(sql);  // the server may never have prepared them
  unconfirmed_.clear();
  sent_.clear();
  if (PQpipelineStatus(conn_) != PQ_PIPELINE_OFF) {
    // What was sent is read up to a sync point and dropped. Before it every statement's
    // results end in one null: two in a row mean the connection has nothing more to give.
    if (PQstatus(conn_) == CONNECTION_OK && PQpipelineSync(conn_) == 1)
      for (int nulls = 0; nulls < 2 && PQstatus(conn_) == CONNECTION_OK;) {
        const Result r(PQgetResult(conn_), PQclear);
        nulls = r ? 0 : nulls + 1;
        if (r && PQresultStatus(r.get()) == PGRES_PIPELINE_SYNC) break;
      }
    PQexitPipelineMode(conn_);
  }
  // The sync point leaves a transaction begun explicitly open (aborted, after a failure).
  if (PQstatus(conn_) == CONNECTION_OK) PQclear(PQexec(conn_, "ROLLBACK"));
}

// Prepared once per SQL text: planning costs more than running. Within a transaction the
// PREPARE goes in the pipeline too; it stands once its result is read.
const std::string& PostgresStateDatabase::prepared(const char* sql) {
  auto found = prepared_.find(sql);
  if (found != prepared_.end()) return found->second;
  const std::string statement = "ribfarm_" + std::to_string(statements_++);
  if (inTransaction_) {
    if (PQsendPrepare(conn_, statement.c_str(), sql, 0, nullptr) != 1) fail(sql);
    sent_.push_back({sql, sql});
    unconfirmed_.push_back(sql);
  } else {
    const Result r(PQprepare(conn_, statement.c_str(), sql, 0, nullptr), PQclear);
    if (!r || PQresultStatus(r.get()) != PGRES_COMMAND_OK) fail(sql, r.get());
  }
  return prepared_.emplace(sql, statement).first->second;
}

void PostgresStateDatabase::run(const char* sql, std::initializer_list<StateValue> params,
                                const std::function<void(const StateRow&)>& row) {
  reconnectIfLost();
  const std::string& statement = prepared(sql);
  const Parameters p(params);
  if (!inTransaction_) {
    const Result r(PQexecPrepared(conn_, statement.c_str(), p.count(), p.values.data(), p.lengths.data(),
                                  p.formats.data(), 0),
                   PQclear);
    const ExecStatusType status = r ? PQresultStatus(r.get()) : PGRES_FATAL_ERROR;
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) fail(sql, r.get());
    if (row)
      for (int i = 0, rows = PQntuples(r.get()); i < rows; ++i) row(PostgresRow(r.get(), i));
    return;
  }
  if (PQsendQueryPrepared(conn_, statement.c_str(), p.count(), p.values.data(), p.lengths.data(), p.formats.data(),
                          0) != 1)
    fail(sql);
  sent_.push_back({sql, nullptr});
  if (!row) {
    if (sent_.size() >= kPipelineDepth) {
      flushRequest();
      readResults();
    }
    return;
  }
  flushRequest();
  readResults(1);
  const Result r = nextResult();
  for (int i = 0, rows = PQntuples(r.get()); i < rows; ++i) row(PostgresRow(r.get(), i));
}

}  // namespace ribfarm::server
