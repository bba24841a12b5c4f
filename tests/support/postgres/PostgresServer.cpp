#include "tests/support/postgres/PostgresServer.h"

#include <libpq-fe.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "tests/support/ShellCommand.h"

namespace ribfarm::test {
namespace fs = std::filesystem;

namespace {

constexpr const char* kUser = "ribfarm";  // the superuser initdb makes
constexpr const char* kPort = "5432";     // names the socket file only: the directory is the test's

// The newest installed PostgreSQL's programs: Debian's versioned directory, else the PATH's.
std::string postgresBin() {
  std::string newest;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/usr/lib/postgresql", ec)) {
    const fs::path bin = entry.path() / "bin";
    if (fs::exists(bin / "initdb") && fs::exists(bin / "pg_ctl") && bin.string() > newest) newest = bin.string();
  }
  if (!newest.empty()) return newest;
  const auto [rc, found] = runShell("command -v pg_ctl");
  return rc == 0 ? fs::path(found.substr(0, found.find('\n'))).parent_path().string() : std::string();
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }  // our paths hold no quote

}  // namespace

PostgresServer* PostgresServer::shared(std::string& why) {
  static std::string failed;
  static std::unique_ptr<PostgresServer> server = startOwn(failed);
  why = failed;
  return server.get();
}

std::unique_ptr<PostgresServer> PostgresServer::startOwn(std::string& why) {
  std::unique_ptr<PostgresServer> s(new PostgresServer());
  if (!s->start(why)) s.reset();
  return s;
}

bool PostgresServer::start(std::string& why) {
  bin_ = postgresBin();
  if (bin_.empty()) {
    why = "no PostgreSQL server programs (initdb, pg_ctl; Debian package postgresql)";
    return false;
  }
  char dir[] = "/tmp/ribfarm-postgres-XXXXXX";
  if (!mkdtemp(dir)) {
    why = "cannot make a temporary directory";
    return false;
  }
  dir_ = dir;
  if (geteuid() == 0) {
    // PostgreSQL refuses root: its directory and processes are nobody's.
    const auto [rc, out] = runShell("command -v setpriv && id -u nobody");
    if (rc != 0 || chown(dir, 65534, 65534) != 0) {
      why = "running as root, and no way to run PostgreSQL as nobody (setpriv from util-linux): " + out;
      return false;
    }
    asUser_ = "setpriv --reuid=nobody --regid=nogroup --clear-groups -- ";
  }
  const std::string data = dir_ + "/data";
  const auto [initRc, initOut] = runShell("timeout 120 " + asUser_ + quoted(bin_ + "/initdb") + " -D " + quoted(data) +
                                          " -U " + kUser + " -A trust -E UTF8 --no-sync");
  if (initRc != 0) {
    why = "initdb failed: " + initOut;
    return false;
  }
  return launch(why);
}

bool PostgresServer::launch(std::string& why) {
  const std::string data = dir_ + "/data";
  // A test's server: no durability (fsync off), no TCP.
  const auto [startRc, startOut] =
      runShell("timeout 120 " + asUser_ + quoted(bin_ + "/pg_ctl") + " start -w -t 60 -D " + quoted(data) + " -l " +
               quoted(dir_ + "/server.log") + " -o \"-k " + dir_ + " -p " + kPort +
               " -c listen_addresses='' -c fsync=off -c full_page_writes=off\"");
  running_ = startRc == 0;
  if (!running_) {
    why = "pg_ctl start failed: " + startOut + runShell("tail -20 " + quoted(dir_ + "/server.log")).second;
    return false;
  }
  return true;
}

std::string PostgresServer::kill() {
  const auto [rc, out] =
      runShell("timeout 60 " + asUser_ + quoted(bin_ + "/pg_ctl") + " stop -w -t 30 -m immediate -D " + quoted(dir_ + "/data"));
  if (rc != 0) return "pg_ctl stop failed: " + out;
  running_ = false;
  return {};
}

std::string PostgresServer::restart() {
  std::string why;
  return launch(why) ? std::string() : why;
}

PostgresServer::~PostgresServer() {
  if (running_)
    runShell("timeout 60 " + asUser_ + quoted(bin_ + "/pg_ctl") + " stop -w -t 30 -m fast -D " + quoted(dir_ + "/data"));
  if (!dir_.empty()) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
}

std::string PostgresServer::uri(const std::string& database, const std::string& query) const {
  return "postgresql://" + std::string(kUser) + "@/" + database + "?host=" + dir_ + "&port=" + kPort +
         (query.empty() ? "" : "&" + query);
}

std::string PostgresServer::exec(const std::string& database, const std::string& sql) const {
  PGconn* conn = PQconnectdb(uri(database).c_str());
  std::string error;
  if (PQstatus(conn) != CONNECTION_OK) {
    error = PQerrorMessage(conn);
  } else {
    PGresult* r = PQexec(conn, sql.c_str());
    const ExecStatusType status = PQresultStatus(r);
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) error = PQresultErrorMessage(r);
    PQclear(r);
  }
  PQfinish(conn);
  return error;
}

std::vector<std::string> PostgresServer::rows(const std::string& uri, const std::string& sql) {
  PGconn* conn = PQconnectdb(uri.c_str());
  std::vector<std::string> out;
  PGresult* r = PQstatus(conn) == CONNECTION_OK ? PQexec(conn, sql.c_str()) : nullptr;
  if (!r || PQresultStatus(r) != PGRES_TUPLES_OK) {
    out.push_back("error: " + std::string(r ? PQresultErrorMessage(r) : PQerrorMessage(conn)));
  } else {
    for (int i = 0; i < PQntuples(r); ++i) {
      std::string row;
      for (int c = 0; c < PQnfields(r); ++c) row += (c ? "|" : "") + std::string(PQgetvalue(r, i, c));
      out.push_back(row);
    }
  }
  PQclear(r);
  PQfinish(conn);
  return out;
}

std::string PostgresServer::createDatabase() {
  const std::string name = "state" + std::to_string(++databases_);
  const std::string error = exec("postgres", "CREATE DATABASE " + name);
  return error.empty() ? uri(name) : std::string();
}

}  // namespace ribfarm::test
