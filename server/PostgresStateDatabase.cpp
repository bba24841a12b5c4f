#include "server/PostgresStateDatabase.h"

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

using Result = std::unique_ptr<PGresult, decltype(&PQclear)>;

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
  exec("BEGIN");
  inTransaction_ = true;
}

void PostgresStateDatabase::commit() {
  inTransaction_ = false;
  const Result r(PQexec(conn_, "COMMIT"), PQclear);
  if (!r || PQresultStatus(r.get()) != PGRES_COMMAND_OK) fail("COMMIT", r.get());
  // A transaction a failed statement aborted answers COMMIT with ROLLBACK.
  if (std::strcmp(PQcmdStatus(r.get()), "COMMIT") != 0) fail("COMMIT", r.get());
}

void PostgresStateDatabase::rollback() noexcept {
  inTransaction_ = false;
  if (PQstatus(conn_) == CONNECTION_OK) PQclear(PQexec(conn_, "ROLLBACK"));
}

// Prepared once per SQL text: planning costs more than running.
const std::string& PostgresStateDatabase::prepared(const char* sql) {
  auto found = prepared_.find(sql);
  if (found != prepared_.end()) return found->second;
  const std::string statement = "ribfarm_" + std::to_string(prepared_.size());
  const Result r(PQprepare(conn_, statement.c_str(), sql, 0, nullptr), PQclear);
  if (!r || PQresultStatus(r.get()) != PGRES_COMMAND_OK) fail(sql, r.get());
  return prepared_.emplace(sql, statement).first->second;
}

void PostgresStateDatabase::run(const char* sql, std::initializer_list<StateValue> params,
                                const std::function<void(const StateRow&)>& row) {
  reconnectIfLost();
  const std::string& statement = prepared(sql);
  // Numbers and states as text, bytes as they are (binary: bytea's text form would read
  // backslashes as escapes).
  std::vector<std::string> texts(params.size());
  std::vector<const char*> values(params.size());
  std::vector<int> lengths(params.size()), formats(params.size());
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
  const Result r(PQexecPrepared(conn_, statement.c_str(), int(n), values.data(), lengths.data(), formats.data(), 0),
                 PQclear);
  const ExecStatusType status = r ? PQresultStatus(r.get()) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) fail(sql, r.get());
  if (!row) return;
  for (int i = 0, rows = PQntuples(r.get()); i < rows; ++i) row(PostgresRow(r.get(), i));
}

}  // namespace ribfarm::server
