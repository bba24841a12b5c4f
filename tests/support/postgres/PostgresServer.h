#pragma once
// A PostgreSQL server of a test's own, from the Debian `postgresql` binaries: initdb in a
// temporary directory, started on a Unix socket there (no TCP port), stopped and removed when
// the process ends. PostgreSQL refuses to run as root, so as root it runs as `nobody`.
#include <memory>
#include <string>
#include <vector>

namespace ribfarm::test {

class PostgresServer {
 public:
  // The process's one server, started at the first call (each test process of a suite has
  // its own); nullptr, with `why` saying why, where there are no PostgreSQL binaries or it
  // cannot start.
  static PostgresServer* shared(std::string& why);
  // A server of the caller's own, for a test that stops and starts it; nullptr as shared().
  static std::unique_ptr<PostgresServer> startOwn(std::string& why);
  ~PostgresServer();  // stops the server and removes its directory
  PostgresServer(const PostgresServer&) = delete;
  PostgresServer& operator=(const PostgresServer&) = delete;

  // A new, empty database (a name of its own per call) and the URI a coordinator takes for it.
  std::string createDatabase();
  // Runs `sql` on `database` as the superuser: "" when it succeeded, else the server's error.
  std::string exec(const std::string& database, const std::string& sql) const;
  // The rows `sql` gives on the database at `uri` (createDatabase's), each its columns' text
  // joined by "|"; one row "error: ..." when it fails.
  static std::vector<std::string> rows(const std::string& uri, const std::string& sql);
  // Stops the server at once, as a crash would (pg_ctl stop -m immediate), and starts it again
  // on the same data: "" when it did, else why not.
  std::string kill();
  std::string restart();
  // The URI of `database`, with `query` (key=value&...) after libpq's own.
  std::string uri(const std::string& database, const std::string& query = {}) const;

 private:
  PostgresServer() = default;
  bool start(std::string& why);
  bool launch(std::string& why);  // pg_ctl start on the data initdb made

  std::string dir_, bin_, asUser_;  // asUser_: the prefix that runs a command as `nobody`, as root
  bool running_ = false;
  int databases_ = 0;
};

}  // namespace ribfarm::test

// Skips the running test where no PostgreSQL server can be started; else `server` names it.
#define RIBFARM_POSTGRES_OR_SKIP(server)                                     \
  std::string server##Why;                                                   \
  ribfarm::test::PostgresServer* server = ribfarm::test::PostgresServer::shared(server##Why); \
  if (!server) GTEST_SKIP() << server##Why
