#include "tests/faults/FarmLedger.h"

#include <sqlite3.h>

#include <map>
#include <regex>
#include <stdexcept>
#include <utility>
#include <vector>

#ifdef RIBFARM_POSTGRESQL
#include "tests/support/postgres/PostgresServer.h"
#endif

namespace ribfarm::faults {

namespace {

using Row = std::vector<std::string>;

// The rows of `sql` (each column as text) on the state at `source`: a state directory's
// SQLite file, read-only beside the running coordinator (WAL lets both go on), or a
// postgresql:// URI.
std::vector<Row> stateRows(const std::string& source, const std::string& sql) {
  std::vector<Row> out;
  if (source.rfind("postgresql://", 0) == 0) {
#ifdef RIBFARM_POSTGRESQL
    for (const std::string& line : test::PostgresServer::rows(source, sql)) {
      if (line.rfind("error: ", 0) == 0) throw std::runtime_error(sql + ": " + line);
      Row row;
      for (size_t at = 0;; ++at) {  // our columns are numbers and states: no "|" in them
        const size_t bar = line.find('|', at);
        row.push_back(line.substr(at, bar - at));
        if (bar == std::string::npos) break;
        at = bar;
      }
      out.push_back(std::move(row));
    }
    return out;
#else
    throw std::runtime_error(source + ": built without PostgreSQL");
#endif
  }
  const std::string path = source + "/state.sqlite";
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    std::string why = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw std::runtime_error(path + ": " + why);
  }
  sqlite3_busy_timeout(db, 5000);
  sqlite3_stmt* s = nullptr;
  int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr);
  if (rc == SQLITE_OK) {
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
      Row row;
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const unsigned char* t = sqlite3_column_text(s, c);
        row.emplace_back(t ? reinterpret_cast<const char*>(t) : "");
      }
      out.push_back(std::move(row));
    }
  }
  const std::string why = sqlite3_errmsg(db);
  sqlite3_finalize(s);
  sqlite3_close(db);
  if (rc != SQLITE_DONE) throw std::runtime_error(sql + ": " + why);
  return out;
}

// "" for every job, else the SQL condition on `column` for job `job`.
std::string ofJob(const char* column, uint64_t job) {
  return job == 0 ? std::string() : " WHERE " + std::string(column) + " = " + std::to_string(job);
}

}  // namespace

FarmLedger readLedger(const std::string& state, uint64_t job, const std::string& coordinatorLog) {
  FarmLedger l;
  for (const Row& row : stateRows(state, "SELECT state FROM tasks" + ofJob("job", job))) {
    ++l.tasks;
    if (row.at(0) == "done") ++l.tasksDone;
  }
  std::map<std::string, std::pair<int, int>> perTask;  // attempts, done attempts
  for (const Row& row :
       stateRows(state, "SELECT a.task, a.outcome FROM attempts a JOIN tasks t ON a.task = t.id" + ofJob("t.job", job))) {
    auto& [attempts, done] = perTask[row.at(0)];
    ++attempts;
    ++l.attempts;
    if (row.at(1) == "done") ++done;
    else ++l.attemptsRedone;
  }
  for (const auto& [task, counts] : perTask) {
    if (counts.first > 1) ++l.tasksRerun;
    if (counts.second > 1) l.duplicateCompletions += counts.second - 1;
  }
  // "job J frame F written": a frame written twice (before and after a restart, say) is a
  // duplicate completion too.
  const std::regex written("job ([0-9]+) frame (-?[0-9]+) written");
  std::map<std::string, int> writes;
  for (auto it = std::sregex_iterator(coordinatorLog.begin(), coordinatorLog.end(), written);
       it != std::sregex_iterator(); ++it)
    if ((job == 0 || (*it)[1] == std::to_string(job)) && ++writes[(*it)[0]] > 1) ++l.duplicateCompletions;
  for (size_t at = coordinatorLog.find("rejected a result"); at != std::string::npos;
       at = coordinatorLog.find("rejected a result", at + 1))
    ++l.resultsRejected;
  return l;
}

std::set<uint64_t> tasksDone(const std::string& state, const std::set<uint64_t>& tasks) {
  std::set<uint64_t> done;
  // SQLite's states are stored as blobs, which never equal a text literal in SQL: compared here.
  for (const Row& row : stateRows(state, "SELECT id, state FROM tasks")) {
    const uint64_t id = std::stoull(row.at(0));
    if (tasks.count(id) && row.at(1) == "done") done.insert(id);
  }
  return done;
}

}  // namespace ribfarm::faults
