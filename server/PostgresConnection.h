#pragma once
// How the coordinator connects to PostgreSQL: libpq's connection string or URI, with
// timeouts that end a call to a server that cannot be reached within seconds (a connect in
// 5 s, unacknowledged data in 5 s, a silent connection found by keepalives in 5 s) instead of
// the system's minutes, so a coordinator cut off from its database notices while it matters
// (LeaderLease.h). The string's own settings win over these; `applicationName` names the
// session in pg_stat_activity (how a new leader finds the old one's sessions).
#include <libpq-fe.h>

#include <memory>
#include <string>

namespace ribfarm::server {

using PostgresConnection = std::unique_ptr<PGconn, decltype(&PQfinish)>;

// The connection, whether or not it succeeded (PQstatus says); never null.
PostgresConnection connectPostgres(const std::string& conninfo, const std::string& applicationName);
// The server as messages name it, from what libpq made of the string: never its password.
std::string postgresName(PGconn* conn);

}  // namespace ribfarm::server
