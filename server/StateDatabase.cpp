#include "server/StateDatabase.h"

#include <stdexcept>

#include "server/SqliteStateDatabase.h"
#ifdef RIBFARM_POSTGRESQL
#include "server/PostgresStateDatabase.h"
#endif

namespace ribfarm::server {

bool isDatabaseUri(std::string_view location) {
  return location.starts_with("postgresql://") || location.starts_with("postgres://");
}

std::unique_ptr<StateDatabase> openStateDatabase(const std::string& location, const std::string& session) {
  if (!isDatabaseUri(location)) return std::make_unique<SqliteStateDatabase>(location);
#ifdef RIBFARM_POSTGRESQL
  return std::make_unique<PostgresStateDatabase>(location, session);
#else
  (void)session;
  throw std::runtime_error("state on " + location.substr(0, location.find(':')) +
                           ": this build has no PostgreSQL support (it was built without libpq; install libpq-dev "
                           "and build again)");
#endif
}

}  // namespace ribfarm::server
