#pragma once
// The coordinator's state on a PostgreSQL server (libpq), for a coordinator whose state
// outlives its host. One coordinator a database: it holds an advisory lock for as long as its
// connection lives, so a second one is refused and a killed one's lock goes with its
// connection (coordinators that share a database take turns by LeaderLease.h first). A
// connection lost between turns is made again (lock included) at the next.
#include <map>
#include <string>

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
  [[noreturn]] void fail(const std::string& what, const PGresult* result = nullptr);

  std::string name_;
  PostgresConnection connection_;
  PGconn* conn_ = nullptr;  // connection_'s
  std::map<const char*, std::string> prepared_;  // statement names by the SQL literal's address
  bool inTransaction_ = false;
};

}  // namespace ribfarm::server
