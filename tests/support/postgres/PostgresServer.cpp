#include "tests/support/postgres/PostgresServer.h"

#include <libpq-fe.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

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

// The parent of process `pid` (from /proc/PID/stat), or 0 for a process gone or a zombie.
pid_t liveParentOf(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return 0;
  const size_t name = line.rfind(')');  // the command name may hold spaces
  if (name == std::string::npos || name + 4 >= line.size() || line[name + 2] == 'Z') return 0;
  return pid_t(std::atol(line.c_str() + name + 4));
}

std::vector<pid_t> childrenOf(pid_t parent) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") == std::string::npos && liveParentOf(pid_t(std::stol(name))) == parent)
      out.push_back(pid_t(std::stol(name)));
  }
  return out;
}

}  // namespace

PostgresServer* PostgresServer::shared(std::string& why) {
  static std::string failed;
  static std::unique_ptr<PostgresServer> server = startOwn(failed);
  why = failed;
  return server.get();
}

std::unique_ptr<PostgresServer> PostgresServer::startOwn(std::string& why, const Tcp& tcp) {
  std::unique_ptr<PostgresServer> s(new PostgresServer());
  s->tcp_ = tcp;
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
  if (!tcp_.addresses.empty()) std::ofstream(data + "/pg_hba.conf", std::ios::app) << "host all all 0.0.0.0/0 trust\n";
  return launch(why);
}

bool PostgresServer::launch(std::string& why) {
  const std::string data = dir_ + "/data";
  // A test's server: no durability (fsync off), TCP only where asked.
  const std::string inNetns = tcp_.netns.empty() ? "" : "ip netns exec " + tcp_.netns + " ";
  const auto [startRc, startOut] =
      runShell("timeout 120 " + inNetns + asUser_ + quoted(bin_ + "/pg_ctl") + " start -w -t 60 -D " + quoted(data) +
               " -l " + quoted(dir_ + "/server.log") + " -o \"-k " + dir_ + " -p " + kPort + " -c listen_addresses='" +
               tcp_.addresses + "' -c fsync=off -c full_page_writes=off\"");
  running_ = startRc == 0;
  if (!running_) {
    why = "pg_ctl start failed: " + startOut + runShell("tail -20 " + quoted(dir_ + "/server.log")).second;
    return false;
  }
  return true;
}

std::string PostgresServer::kill() {
  std::ifstream lock(dir_ + "/data/postmaster.pid");
  pid_t postmaster = 0;
  if (!(lock >> postmaster) || postmaster <= 0) return "no postmaster.pid in " + dir_ + "/data";
  // Stopped first, so it starts no backend and restarts none between the list and the kill.
  if (::kill(postmaster, SIGSTOP) != 0) return "the postmaster " + std::to_string(postmaster) + " is not running";
  std::vector<pid_t> all = childrenOf(postmaster);
  all.push_back(postmaster);
  for (pid_t p : all) ::kill(p, SIGKILL);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  // Gone means reaped, not a zombie: the restarted postmaster takes a live pid in its lock
  // file (kill(pid, 0) succeeds on a zombie) for a server still running.
  for (pid_t p : all)
    while (::kill(p, 0) == 0) {
      if (std::chrono::steady_clock::now() > until) return "PostgreSQL process " + std::to_string(p) + " outlived SIGKILL";
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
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

std::string PostgresServer::tcpUri(const std::string& address, const std::string& database) {
  return "postgresql://" + std::string(kUser) + "@" + address + ":" + kPort + "/" + database;
}

std::string PostgresServer::databaseOf(const std::string& uri) {
  const size_t slash = uri.find('/', uri.find('@'));
  return uri.substr(slash + 1, uri.find('?', slash) - slash - 1);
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
