#pragma once
// A PostgreSQL server of a test's own, from the Debian `postgresql` binaries: initdb in a
// temporary directory, started on a Unix socket there, stopped and removed when the process
// ends. PostgreSQL refuses to run as root, so as root it runs as `nobody`. A server of a
// test's own may also listen on TCP inside a network namespace (the fault suite's database
// host); its Unix socket, a file, still reaches it from any namespace.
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
  // Where a server of a test's own listens besides its Unix socket: TCP on `addresses`
  // (comma-separated) in network namespace `netns`, open to every client (trust).
  struct Tcp {
    std::string netns, addresses;
  };
  // A server of the caller's own, for a test that stops and starts it; nullptr as shared().
  static std::unique_ptr<PostgresServer> startOwn(std::string& why, const Tcp& tcp = {});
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
  // Kills the server as a crash of its host would: SIGKILL to the postmaster and every
  // backend at once, back once they are gone; restart() starts it again on the same data
  // (crash recovery). "" when it did, else why not.
  std::string kill();
  std::string restart();
  // The URI of `database` on the Unix socket, with `query` (key=value&...) after libpq's own.
  std::string uri(const std::string& database, const std::string& query = {}) const;
  // The URI of `database` over TCP at `address` (one of Tcp::addresses).
  static std::string tcpUri(const std::string& address, const std::string& database);
  // The database name of a URI createDatabase made.
  static std::string databaseOf(const std::string& uri);

 private:
  PostgresServer() = default;
  bool start(std::string& why);
  bool launch(std::string& why);  // pg_ctl start on the data initdb made

  std::string dir_, bin_, asUser_;  // asUser_: the prefix that runs a command as `nobody`, as root
  Tcp tcp_;
  bool running_ = false;
  int databases_ = 0;
};

}  // namespace ribfarm::test

// Skips the running test where no PostgreSQL server can be started; else `server` names it.
#define RIBFARM_POSTGRES_OR_SKIP(server)                                     \
  std::string server##Why;                                                   \
  ribfarm::test::PostgresServer* server = ribfarm::test::PostgresServer::shared(server##Why); \
  if (!server) GTEST_SKIP() << server##Why
