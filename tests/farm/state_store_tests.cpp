// StateStore against a state directory from before a column was added: it opens, reads the
// old rows with the new field's default, and keeps the new field from then on.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>

#include "StateStore.h"

using namespace ribfarm::server;
namespace fs = std::filesystem;

TEST(StateStore, ADatabaseWithoutTheReceivingColumnOpensAndKeepsItFromThenOn) {
  const std::string dir = "/tmp/ribfarm-state-store-test-" + std::to_string(getpid());
  fs::create_directories(dir);
  const std::string path = dir + "/state.sqlite";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "CREATE TABLE jobs(id INTEGER PRIMARY KEY, name BLOB, priority INTEGER, state BLOB, out_dir BLOB, "
                         "video BLOB, source_name BLOB, error BLOB, log BLOB, retries INTEGER, created REAL, noop INTEGER);"
                         "INSERT INTO jobs(name, priority, state, out_dir, video, source_name, error, log, retries, created, noop) "
                         "VALUES('old', 0, 'running', '.', '', '<stream 127.0.0.1:1>', '', '', 3, 0, 0);",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  {
    StateStore store(path);
    auto old = store.job(1);
    ASSERT_TRUE(old);
    EXPECT_EQ(old->name, "old");
    EXPECT_FALSE(old->receiving);
    JobRecord streamed;
    streamed.name = "streamed";
    streamed.state = "queued";
    streamed.receiving = true;
    store.begin();
    const JobId id = store.addJob(streamed);
    store.commit();
    EXPECT_TRUE(store.job(id)->receiving);
  }
  StateStore reopened(path);  // the column is there now: no second ALTER TABLE
  EXPECT_TRUE(reopened.jobs().back().receiving);
  fs::remove_all(dir);
}
