// A worker killed by its task, reported in its next hello, without sockets or clocks: the
// signal is named, a lost lease is claimed only with its secret and task and only once, the
// most recent leases are kept, and a job's error is rewritten only where it ends with the
// lost attempt's error.
#include <gtest/gtest.h>

#include <csignal>

#include "server/CrashReports.h"

using namespace ribfarm::server;
namespace v1 = ribfarm::v1;

namespace {

v1::TaskCrash crashOf(uint64_t leaseId, TaskId task, const std::string& secret) {
  v1::TaskCrash c;
  c.set_lease_id(leaseId);
  c.set_task_id(task);
  c.set_lease_token(secret);
  c.set_signal(SIGSEGV);
  return c;
}

}  // namespace

TEST(CrashReports, TheSignalIsNamedWhenItHasAName) {
  EXPECT_EQ(killedWorkerText(SIGSEGV), "task killed its worker (signal 11, SIGSEGV)");
  EXPECT_EQ(killedWorkerText(SIGKILL), "task killed its worker (signal 9, SIGKILL)");
  EXPECT_EQ(killedWorkerText(0), "task killed its worker (signal 0)");
  EXPECT_EQ(killedWorkerText(-3), "task killed its worker (signal -3)");
  EXPECT_EQ(killedWorkerText(99), "task killed its worker (signal 99)");
}

TEST(CrashReports, ALostLeaseIsClaimedWithItsSecretAndTaskOnce) {
  LostLeases lost;
  lost.add(7, {"secret", 70, 1, "worker h (1)", "worker h (1) stopped answering"});
  EXPECT_FALSE(lost.claim(crashOf(7, 70, "guess")));
  EXPECT_FALSE(lost.claim(crashOf(7, 71, "secret"))) << "another task";
  EXPECT_FALSE(lost.claim(crashOf(8, 70, "secret"))) << "another lease";
  const std::optional<LostLease> claimed = lost.claim(crashOf(7, 70, "secret"));
  ASSERT_TRUE(claimed);
  EXPECT_EQ(claimed->job, 1u);
  EXPECT_EQ(claimed->name, "worker h (1)");
  EXPECT_EQ(claimed->error, "worker h (1) stopped answering");
  EXPECT_FALSE(lost.claim(crashOf(7, 70, "secret"))) << "a report counts once";
}

TEST(CrashReports, OnlyTheMostRecentLeasesAreKept) {
  LostLeases lost;
  for (uint64_t id = 1; id <= LostLeases::kKept + 2; ++id) lost.add(id, {"s", id, 1, "w", "e"});
  EXPECT_EQ(lost.size(), LostLeases::kKept);
  EXPECT_FALSE(lost.claim(crashOf(2, 2, "s"))) << "among the oldest";
  EXPECT_TRUE(lost.claim(crashOf(3, 3, "s")));
  EXPECT_TRUE(lost.claim(crashOf(LostLeases::kKept + 2, LostLeases::kKept + 2, "s")));
}

TEST(CrashReports, AJobsErrorIsRewrittenOnlyWhereItEndsWithTheLostAttempt) {
  const std::string was = "worker h (1) stopped answering (no heartbeat for 3 s)";
  const std::string now = "worker h (1): task killed its worker (signal 11, SIGSEGV)";
  EXPECT_EQ(rewrittenJobError("frame 3: " + was, was, now), "frame 3: " + now);
  EXPECT_EQ(rewrittenJobError("frame 3: " + was + " and more", was, now), std::nullopt);
  EXPECT_EQ(rewrittenJobError("frame 3: video failed", was, now), std::nullopt);
  EXPECT_EQ(rewrittenJobError(was, was, now), std::nullopt) << "the job's error names its frame first";
}
