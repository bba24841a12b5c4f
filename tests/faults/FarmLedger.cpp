#include "tests/faults/FarmLedger.h"

#include <sqlite3.h>

#include <map>
#include <regex>
#include <stdexcept>
#include <utility>

namespace ribfarm::faults {

namespace {

// A read-only connection: the coordinator keeps writing (WAL lets both go on).
class ReadOnlyDb {
 public:
  explicit ReadOnlyDb(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw std::runtime_error(path + ": " + why);
    }
    sqlite3_busy_timeout(db_, 5000);
  }
  ~ReadOnlyDb() { sqlite3_close(db_); }
  // Calls `row` for each row of `sql` with `job` bound to its first parameter (if any).
  template <typename Row>
  void query(const char* sql, int64_t job, Row row) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string(sql) + ": " + sqlite3_errmsg(db_));
    if (sqlite3_bind_parameter_count(s) > 0) sqlite3_bind_int64(s, 1, job);
    int rc;
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) row(s);
    sqlite3_finalize(s);
    if (rc != SQLITE_DONE) throw std::runtime_error(std::string(sql) + ": " + sqlite3_errmsg(db_));
  }

 private:
  sqlite3* db_ = nullptr;
};

std::string text(sqlite3_stmt* s, int column) {
  const unsigned char* t = sqlite3_column_text(s, column);
  return t ? reinterpret_cast<const char*>(t) : "";
}

}  // namespace

FarmLedger readLedger(const std::string& stateDir, uint64_t job, const std::string& coordinatorLog) {
  FarmLedger l;
  ReadOnlyDb db(stateDir + "/state.sqlite");
  db.query("SELECT state FROM tasks WHERE ?1 = 0 OR job = ?1", int64_t(job), [&](sqlite3_stmt* s) {
    ++l.tasks;
    if (text(s, 0) == "done") ++l.tasksDone;
  });
  std::map<int64_t, std::pair<int, int>> perTask;  // attempts, done attempts
  db.query("SELECT a.task, a.outcome FROM attempts a JOIN tasks t ON a.task = t.id WHERE ?1 = 0 OR t.job = ?1", int64_t(job),
           [&](sqlite3_stmt* s) {
             auto& [attempts, done] = perTask[sqlite3_column_int64(s, 0)];
             ++attempts;
             ++l.attempts;
             if (text(s, 1) == "done") ++done;
             else ++l.attemptsRedone;
           });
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

std::set<uint64_t> tasksDone(const std::string& stateDir, const std::set<uint64_t>& tasks) {
  std::set<uint64_t> done;
  ReadOnlyDb db(stateDir + "/state.sqlite");
  // States are stored as blobs, which never equal a text literal in SQL: compared here.
  db.query("SELECT id, state FROM tasks", 0, [&](sqlite3_stmt* s) {
    const uint64_t id = uint64_t(sqlite3_column_int64(s, 0));
    if (tasks.count(id) && text(s, 1) == "done") done.insert(id);
  });
  return done;
}

}  // namespace ribfarm::faults
