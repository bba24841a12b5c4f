// Worker sessions without sockets or clocks: what a worker says of itself is bounded, a
// worker silent past the heartbeat expiry is found, heartbeats are due once an interval, and
// its results add up in the list `ribfarm workers` shows.
#include <gtest/gtest.h>

#include "server/WorkerSessions.h"

using namespace ribfarm::server;
namespace v1 = ribfarm::v1;

namespace {

v1::WorkerHello hello(const std::string& host, uint32_t slots) {
  v1::WorkerHello h;
  h.set_host(host);
  h.set_version("1.0");
  h.set_cores(8);
  h.set_slots(slots);
  return h;
}

}  // namespace

TEST(WorkerSessions, WhatAWorkerSaysOfItselfIsBoundedAndEscaped) {
  WorkerSessions sessions(1, 3, 0);
  const WorkerSession& w = sessions.join("peer", hello(std::string(1000, 'h') + "\n", 0), "abcd", 10);
  EXPECT_LE(w.hello.host().size(), 300u);
  EXPECT_EQ(w.hello.host().find('\n'), std::string::npos);
  EXPECT_EQ(w.hello.slots(), 1u) << "no slots asked for: one";
  EXPECT_EQ(sessions.join("hoarder", hello("h", 1u << 30), "ef", 10).hello.slots(), WorkerSessions::kMaxSlots);
  EXPECT_EQ(sessions.size(), 2u);
}

TEST(WorkerSessions, NamedByHostAndIdNeverByRoutingId) {
  WorkerSessions sessions(1, 3, 0);
  sessions.join("routing-id", hello("render7", 2), "0a1b", 0);
  EXPECT_EQ(sessions.name("routing-id"), "worker render7 (0a1b)");
  EXPECT_EQ(sessions.name("someone"), "an unknown worker");
  sessions.leave("routing-id");
  EXPECT_FALSE(sessions.has("routing-id"));
  EXPECT_EQ(sessions.name("routing-id"), "an unknown worker");
}

TEST(WorkerSessions, AWorkerSilentPastTheExpiryIsFound) {
  WorkerSessions sessions(1, 3, 0);
  sessions.join("a", hello("a", 2), "1", 100);
  sessions.join("b", hello("b", 2), "2", 100);
  sessions.heard("b", 102);
  sessions.heard("unknown", 102);  // no session made for it
  EXPECT_TRUE(sessions.silent(103).empty()) << "three seconds is not past the expiry";
  EXPECT_EQ(sessions.silent(103.5), std::vector<WorkerId>{"a"});
  EXPECT_EQ(sessions.silent(105.5), (std::vector<WorkerId>{"a", "b"}));
  EXPECT_EQ(sessions.size(), 2u);
}

TEST(WorkerSessions, HeartbeatsAreDueOnceAnInterval) {
  WorkerSessions sessions(1, 3, 50);
  EXPECT_FALSE(sessions.heartbeatDue(50.5)) << "the first an interval after the start";
  EXPECT_TRUE(sessions.heartbeatDue(51));
  EXPECT_FALSE(sessions.heartbeatDue(51.9));
  EXPECT_TRUE(sessions.heartbeatDue(52.2));
  EXPECT_FALSE(sessions.heartbeatDue(53.1)) << "counted from the last one sent";
  EXPECT_DOUBLE_EQ(sessions.expirySeconds(), 3);
}

TEST(WorkerSessions, TheListShowsResultsLeasesAndIdleTime) {
  WorkerSessions sessions(1, 3, 0);
  Scheduler scheduler;
  sessions.join("w", hello("render1", 2), "ff", 10);
  scheduler.addWorker("w", 2);
  scheduler.addJob(1, 0);
  scheduler.addTask(7, 1);
  ASSERT_TRUE(scheduler.assign("w", 10));
  sessions.attemptEnded("w", true);
  sessions.attemptEnded("w", false);
  sessions.attemptEnded("w", true);
  sessions.spent("w", 2.5, 0.5);
  sessions.spent("w", 1.0, 0.25);
  sessions.heard("w", 12);
  const v1::WorkerList list = sessions.list(scheduler, 15);
  ASSERT_EQ(list.workers_size(), 1);
  const v1::WorkerInfo& info = list.workers(0);
  EXPECT_EQ(info.id(), "ff");
  EXPECT_EQ(info.host(), "render1");
  EXPECT_EQ(info.cores(), 8u);
  EXPECT_EQ(info.tasks_done(), 2u);
  EXPECT_EQ(info.tasks_failed(), 1u);
  EXPECT_DOUBLE_EQ(info.task_seconds(), 3.5);
  EXPECT_DOUBLE_EQ(info.wait_seconds(), 0.75);
  EXPECT_DOUBLE_EQ(info.idle_seconds(), 3);
  ASSERT_EQ(info.task_ids_size(), 1);
  EXPECT_EQ(info.task_ids(0), 7u);
  EXPECT_EQ(info.running(), 1u);
}

TEST(WorkerSessions, SayingHelloAgainStartsAFreshSession) {
  WorkerSessions sessions(1, 3, 0);
  sessions.join("w", hello("render1", 2), "old", 0);
  sessions.attemptEnded("w", true);
  sessions.leave("w");
  const WorkerSession& again = sessions.join("w", hello("render1", 4), "new", 5);
  EXPECT_EQ(again.id, "new");
  EXPECT_EQ(again.done, 0u);
  EXPECT_EQ(again.hello.slots(), 4u);
  EXPECT_DOUBLE_EQ(again.lastSeen, 5);
}

TEST(WorkerSessions, TheListKeepsTheLatestFailuresOnly) {
  WorkerSessions sessions(1, 3, 0);
  Scheduler scheduler;
  sessions.join("w", hello("render1", 2), "ff", 0);
  for (size_t n = 1; n <= WorkerSessions::kRecentErrors + 2; ++n)
    sessions.attemptEnded("w", false, "task " + std::to_string(n) + ": cannot open \xff.tex");
  sessions.attemptEnded("w", true);
  const v1::WorkerInfo info = sessions.list(scheduler, 0).workers(0);
  ASSERT_EQ(size_t(info.recent_errors_size()), WorkerSessions::kRecentErrors);
  EXPECT_EQ(info.recent_errors(0), "task 3: cannot open \\xFF.tex") << "the oldest two went; bytes escaped";
  EXPECT_EQ(info.recent_errors(4), "task 7: cannot open \\xFF.tex");
  EXPECT_EQ(info.tasks_failed(), WorkerSessions::kRecentErrors + 2);
}

// The silence order is kept as workers are heard, in any order of times, and as they leave.
TEST(WorkerSessions, SilentWorkersAreFoundWhateverOrderTheyWereHeardIn) {
  WorkerSessions sessions(1, 3, 0);
  sessions.join("a", hello("a", 1), "1", 100);
  sessions.join("b", hello("b", 1), "2", 101);
  sessions.join("c", hello("c", 1), "3", 102);
  sessions.heard("a", 103);
  sessions.heard("c", 101.5);  // an earlier time than it had: its place moves back
  EXPECT_EQ(sessions.silent(104.6), (std::vector<WorkerId>{"b", "c"}));
  sessions.leave("b");
  EXPECT_EQ(sessions.silent(104.6), std::vector<WorkerId>{"c"});
  sessions.join("b", hello("b", 1), "4", 104);
  EXPECT_EQ(sessions.silent(106.5), (std::vector<WorkerId>{"a", "c"})) << "by routing id";
  EXPECT_EQ(sessions.silent(107.5), (std::vector<WorkerId>{"a", "b", "c"}));
}
