#pragma once
// The coordinator's state on a PostgreSQL server (libpq), for a coordinator whose state
// outlives its host. One coordinator a database: it holds an advisory lock for as long as its
// connection lives, so a second one is refused and a killed one's lock goes with its
// connection (coordinators that share a database take turns by LeaderLease.h first). A
// connection lost between turns is made again (lock included) at the next.
//
// Within a transaction the statements go in libpq's pipeline mode: a statement without rows
// for the caller is sent without waiting for its result, and the results are read when a
// statement's rows are wanted, when kPipelineDepth are waiting, or at the commit. A turn of
// the coordinator then waits on the server about twice (its leader epoch, its COMMIT)
// instead of once a statement, which on a loaded host, where each wait is a wake-up of the
// server's process, was most of its time. A failed statement fails the transaction at the
// next read or at the commit, named as it would have been at once; nothing is acknowledged
// before the commit's result.
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "server/PostgresConnection.h"
#include "server/StateDatabase.h"

namespace ribfarm::server {

class PostgresStateDatabase final : public StateDatabase {
 public:
  // `conninfo`: a postgresql:// URI or libpq's key=value form; `session` names the connection
  // on the server (PostgresConnection.h). Makes the tables when missing.
  PostgresStateDatabase(const std::string& conninfo, const std::string& session);
  PostgresStateDatabase(const PostgresStateDatabase&) = delete;
  PostgresStateDatabase& operator=(const PostgresStateDatabase&) = delete;

  const std::string& name() const override { return name_; }
  void begin() override;
  void commit() override;
  void rollback() noexcept override;
  void run(const char* sql, std::initializer_list<StateValue> params,
           const std::function<void(const StateRow&)>& row) override;

 private:
  void lock();
  void reconnectIfLost();
  const std::string& prepared(const char* sql);
  void exec(const std::string& sql);
  void sendCommand(const char* sql);  // a command without parameters, into the pipeline
  // The result of the first statement sent and not read; throws when it failed.
  using Result = std::unique_ptr<PGresult, decltype(&PQclear)>;
  Result nextResult();
  // Reads the results of the statements sent, all but the last `keep`; throws at the first failed.
  void readResults(size_t keep = 0);
  void flushRequest();  // asks for the results sent so far, the transaction having sent one
  [[noreturn]] void fail(const std::string& what, const PGresult* result = nullptr);

  std::string name_;
  PostgresConnection connection_;
  PGconn* conn_ = nullptr;  // connection_'s
  std::map<const char*, std::string> prepared_;  // statement names by the SQL literal's address
  uint64_t statements_ = 0;  // prepared so far: the next one's name
  // Sent within the transaction, results not yet read, in order: the SQL, and for a PREPARE
  // the key whose entry in prepared_ stands only once its result is read.
  struct Sent {
    const char* sql;
    const char* preparing;
  };
  std::deque<Sent> sent_;
  std::vector<const char*> unconfirmed_;  // prepared_ entries whose PREPARE is still unread
  bool inTransaction_ = false;
};

}  // namespace ribfarm::server
