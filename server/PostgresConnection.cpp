#include "server/PostgresConnection.h"

#include <new>

namespace ribfarm::server {

PostgresConnection connectPostgres(const std::string& conninfo, const std::string& applicationName) {
  // Processed in order, the last value of a key winning: the defaults first, then the string
  // expanded in dbname's place, so its own settings override them; the session's name last.
  const char* keys[] = {"connect_timeout", "tcp_user_timeout", "keepalives", "keepalives_idle", "keepalives_interval",
                        "keepalives_count", "dbname", "application_name", nullptr};
  const char* values[] = {"5", "5000", "1", "2", "1", "3", conninfo.c_str(), applicationName.c_str(), nullptr};
  PostgresConnection conn(PQconnectdbParams(keys, values, 1), PQfinish);
  if (!conn) throw std::bad_alloc();
  return conn;
}

std::string postgresName(PGconn* conn) {
  return "postgresql://" + std::string(PQuser(conn) ? PQuser(conn) : "") + "@" + (PQhost(conn) ? PQhost(conn) : "") + ":" +
         (PQport(conn) ? PQport(conn) : "") + "/" + (PQdb(conn) ? PQdb(conn) : "");
}

}  // namespace ribfarm::server
