#pragma once
// What the coordinator's state store needs of a database: transactions, and statements with
// numbered parameters ($1, $2, ...) whose rows are read one by one. SQLite (a file,
// SqliteStateDatabase) and PostgreSQL (a server, PostgresStateDatabase) provide it;
// StateStore holds the SQL, the same text for both.
//
// Every failure throws farm::StorageFault naming the database (name()), the statement and
// the database's reason: the SQL is fixed, so a failure is the storage's (full, unwritable,
// the server gone), never the caller's.
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <variant>

namespace ribfarm::server {

// A state's text, for a TEXT column CHECKed against its enum's texts (toText's literals).
struct StateText {
  const char* text;
};
// A parameter: an integer, a real, bytes (names, paths, serialized offers) or a state.
using StateValue = std::variant<int64_t, double, std::string_view, StateText>;

// One row of a statement's result; a NULL reads as 0 or as no bytes.
class StateRow {
 public:
  virtual int64_t integer(int column) const = 0;
  virtual double real(int column) const = 0;
  virtual std::string bytes(int column) const = 0;  // a bytes or text column

 protected:
  ~StateRow() = default;
};

class StateDatabase {
 public:
  virtual ~StateDatabase() = default;
  // The database as messages name it: the file's path, or the server's URI without a password.
  virtual const std::string& name() const = 0;
  virtual void begin() = 0;
  virtual void commit() = 0;
  virtual void rollback() noexcept = 0;
  // Runs `sql` with `params`, handing `row` each row it gives. `sql` is a literal: it is
  // prepared once and the prepared statement cached by its address.
  virtual void run(const char* sql, std::initializer_list<StateValue> params,
                   const std::function<void(const StateRow&)>& row = {}) = 0;
};

// A database URI (postgresql://... or postgres://...) rather than a file path.
bool isDatabaseUri(std::string_view location);
// The database at `location`: a URI opens PostgreSQL (libpq's conninfo; `session` names the
// connection on the server), anything else is an SQLite file. Its tables are made when missing.
std::unique_ptr<StateDatabase> openStateDatabase(const std::string& location,
                                                 const std::string& session = "ribfarm-coordinator");

}  // namespace ribfarm::server
