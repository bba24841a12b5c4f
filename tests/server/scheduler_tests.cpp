// The scheduler without sockets: leases and fencing tokens, exactly-once completion, expiry
// when a worker is lost, retries, exclusion, priorities, fair share, pause and cancel.
#include <gtest/gtest.h>

#include "server/Scheduler.h"

using namespace ribfarm::server;

TEST(Scheduler, LeaseCarriesTaskAndFirstFencingToken) {
  Scheduler s;
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addWorker("w", 1);
  auto lease = s.assign("w");
  ASSERT_TRUE(lease);
  EXPECT_EQ(lease->task, 10u);
  EXPECT_EQ(lease->job, 1u);
  EXPECT_EQ(lease->token, 1u);
  EXPECT_EQ(lease->worker, "w");
  EXPECT_FALSE(s.assign("w")) << "one slot, one task";
  EXPECT_EQ(s.complete(*lease, true).kind, Verdict::Accepted);
}

TEST(Scheduler, TaskCompletesExactlyOnce) {
  Scheduler s;
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addWorker("w", 1);
  auto lease = s.assign("w");
  ASSERT_EQ(s.complete(*lease, true).kind, Verdict::Accepted);
  Verdict again = s.complete(*lease, true);
  EXPECT_EQ(again.kind, Verdict::Rejected);
  EXPECT_NE(again.reason.find("not live"), std::string::npos) << again.reason;
}

TEST(Scheduler, WrongFencingTokenOrWorkerIsRejected) {
  Scheduler s;
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addWorker("w", 1);
  auto lease = s.assign("w");
  Lease forged = *lease;
  forged.token = 7;
  EXPECT_EQ(s.complete(forged, true).kind, Verdict::Rejected);
  forged = *lease;
  forged.worker = "other";
  EXPECT_EQ(s.complete(forged, true).kind, Verdict::Rejected);
  forged = *lease;
  forged.secret = std::string(16, '\0');
  EXPECT_EQ(s.complete(forged, true).kind, Verdict::Rejected);
  EXPECT_EQ(s.complete(*lease, true).kind, Verdict::Accepted) << "the real lease is still live";
}

TEST(Scheduler, LeaseSecretsAre128RandomBits) {
  Scheduler s;
  s.addJob(1, 0);
  for (TaskId t = 10; t < 13; ++t) s.addTask(t, 1);
  s.addWorker("w", 2);
  auto a = s.assign("w"), b = s.assign("w");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->secret.size(), 16u);
  EXPECT_NE(a->secret, b->secret);
}

TEST(Scheduler, MadeUpResultsEarnNoSlots) {
  Scheduler s;
  s.addJob(1, 0);
  for (TaskId t = 10; t < 20; ++t) s.addTask(t, 1);
  s.addWorker("w", 1);
  auto lease = s.assign("w");
  ASSERT_TRUE(lease);
  for (uint64_t id = 100; id < 110; ++id) {
    Lease madeUp = *lease;
    madeUp.leaseId = id;
    EXPECT_EQ(s.complete(madeUp, false).kind, Verdict::Rejected);
  }
  EXPECT_FALSE(s.assign("w")) << "still one slot, still taken";
  Lease wrongSecret = *lease;
  wrongSecret.secret.clear();
  EXPECT_EQ(s.complete(wrongSecret, false).kind, Verdict::Rejected);
  EXPECT_FALSE(s.assign("w"));
  EXPECT_EQ(s.complete(*lease, true).kind, Verdict::Accepted);
  EXPECT_TRUE(s.assign("w")) << "its real result frees the slot";
}

TEST(Scheduler, LostWorkerExpiresLeaseAndLateResultIsRejected) {
  Scheduler s;
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addWorker("a", 1);
  s.addWorker("b", 1);
  auto first = s.assign("a");
  ASSERT_TRUE(first);
  auto lost = s.removeWorker("a");
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].verdict.kind, Verdict::Retrying);
  EXPECT_EQ(s.pendingTasks(), 1u);
  auto second = s.assign("b");
  ASSERT_TRUE(second);
  EXPECT_EQ(second->task, 10u);
  EXPECT_EQ(second->token, 2u) << "a new attempt gets the next fencing token";
  EXPECT_GT(second->leaseId, first->leaseId);
  // The stopped worker comes back and says hello again under the same name: its old lease
  // stays dead.
  s.addWorker("a", 1);
  EXPECT_EQ(s.complete(*first, true).kind, Verdict::Rejected);
  EXPECT_EQ(s.complete(*second, true).kind, Verdict::Accepted);
}

TEST(Scheduler, LeaseIdsContinuePastARestart) {
  Scheduler before;
  before.addJob(1, 0);
  before.addTask(10, 1);
  before.addWorker("w", 1);
  auto old = before.assign("w");
  Scheduler after(SchedulerSettings{3, 3, before.nextLeaseId()});
  after.addJob(1, 0);
  after.addTask(10, 1, old->token);
  after.addWorker("w", 1);
  auto fresh = after.assign("w");
  EXPECT_GT(fresh->leaseId, old->leaseId);
  EXPECT_EQ(fresh->token, old->token + 1);
  EXPECT_EQ(after.complete(*old, true).kind, Verdict::Rejected);
}

TEST(Scheduler, RetriesThenFails) {
  Scheduler s(SchedulerSettings{2, 100, 1});
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addWorker("w", 1);
  for (int attempt = 1; attempt <= 2; ++attempt) {
    auto lease = s.assign("w");
    ASSERT_TRUE(lease);
    EXPECT_EQ(s.complete(*lease, false).kind, Verdict::Retrying);
  }
  auto last = s.assign("w");
  ASSERT_TRUE(last);
  EXPECT_EQ(last->token, 3u);
  EXPECT_EQ(s.complete(*last, false).kind, Verdict::Failed);
  EXPECT_FALSE(s.assign("w"));
}

TEST(Scheduler, WorkerFailingAJobRepeatedlyIsExcludedFromIt) {
  Scheduler s(SchedulerSettings{10, 3, 1});
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addWorker("bad", 1);
  for (int i = 0; i < 3; ++i) s.complete(*s.assign("bad"), false);
  EXPECT_TRUE(s.excluded("bad", 1));
  EXPECT_FALSE(s.assign("bad"));
  s.addWorker("good", 1);
  auto lease = s.assign("good");
  ASSERT_TRUE(lease);
  EXPECT_EQ(lease->task, 10u);
}

namespace {

// A scheduler where job 1 (tasks 10 and 11) has excluded workers a and b, and job 2 (task 20)
// excluded no one: each worker failed task 10 three times (ten retries, so it never fails).
Scheduler excludedEverywhere() {
  Scheduler s(SchedulerSettings{10, 3, 1});
  s.addJob(1, 1);
  s.addTask(10, 1);
  s.addTask(11, 1);
  s.addJob(2, 0);
  s.addTask(20, 2);
  for (const char* w : {"a", "b"}) {
    s.addWorker(w, 1);
    for (int i = 0; i < 3; ++i) {
      auto lease = s.assign(w);
      EXPECT_TRUE(lease && lease->job == 1u);
      EXPECT_EQ(s.complete(*lease, false).kind, Verdict::Retrying);
    }
    s.removeWorker(w);
  }
  s.addWorker("a", 1);
  s.addWorker("b", 1);
  return s;
}

}  // namespace

TEST(Scheduler, TasksEveryConnectedWorkerIsExcludedFromFailAfterTheGrace) {
  Scheduler s = excludedEverywhere();
  ASSERT_TRUE(s.excluded("a", 1) && s.excluded("b", 1));
  EXPECT_TRUE(s.failUnrunnable(100, 3).empty()) << "blocked from now: a joining worker has 3 s";
  EXPECT_TRUE(s.failUnrunnable(102.5, 3).empty());
  auto failed = s.failUnrunnable(103, 3);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0].job, 1u);
  EXPECT_EQ(failed[0].tasks, (std::vector<TaskId>{10, 11}));
  EXPECT_EQ(failed[0].excludedWorkers, (std::vector<WorkerId>{"a", "b"}));
  EXPECT_EQ(s.pendingTasks(), 1u) << "job 2 still waits for its worker";
  auto other = s.assign("a");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->task, 20u);
  EXPECT_TRUE(s.failUnrunnable(200, 3).empty()) << "each task fails once";
}

TEST(Scheduler, AWorkerJoiningInTheGraceTakesTheTasksAndLeavingStartsItAgain) {
  Scheduler s = excludedEverywhere();
  s.complete(*s.assign("a"), true);  // job 2's task, out of the way
  EXPECT_TRUE(s.failUnrunnable(100, 3).empty());
  s.addWorker("c", 1);
  EXPECT_TRUE(s.failUnrunnable(102, 3).empty());
  EXPECT_TRUE(s.failUnrunnable(110, 3).empty()) << "c may run job 1";
  s.removeWorker("c");
  EXPECT_TRUE(s.failUnrunnable(111, 3).empty()) << "the grace starts again when c leaves";
  EXPECT_TRUE(s.failUnrunnable(113.5, 3).empty());
  auto failed = s.failUnrunnable(114, 3);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0].tasks.size(), 2u);
}

TEST(Scheduler, TasksWaitWhileNoWorkerIsConnectedOrTheJobIsPaused) {
  Scheduler s = excludedEverywhere();
  s.setJobState(1, JobRunState::Paused);
  EXPECT_TRUE(s.failUnrunnable(100, 3).empty());
  EXPECT_TRUE(s.failUnrunnable(200, 3).empty()) << "a paused job starts nothing: nothing to decide";
  s.setJobState(1, JobRunState::Active);
  s.removeWorker("a");
  s.removeWorker("b");
  EXPECT_TRUE(s.failUnrunnable(300, 3).empty());
  EXPECT_TRUE(s.failUnrunnable(400, 3).empty()) << "an empty farm may yet get workers";
  EXPECT_EQ(s.pendingTasks(), 3u);
}

TEST(Scheduler, HigherPriorityFirstThenFairShare) {
  Scheduler s;
  s.addJob(1, 0);
  s.addJob(2, 5);
  s.addJob(3, 0);
  for (TaskId t = 10; t < 13; ++t) s.addTask(t, 1);
  s.addTask(20, 2);
  for (TaskId t = 30; t < 33; ++t) s.addTask(t, 3);
  s.addWorker("w", 5);
  std::vector<JobId> order;
  for (int i = 0; i < 5; ++i) order.push_back(s.assign("w")->job);
  EXPECT_EQ(order, (std::vector<JobId>{2, 1, 3, 1, 3})) << "priority 5 first, then jobs 1 and 3 in turn";
}

TEST(Scheduler, PauseHoldsAndCancelRevokes) {
  Scheduler s;
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addTask(11, 1);
  s.addWorker("w", 2);
  auto running = s.assign("w");
  s.setJobState(1, JobRunState::Paused);
  EXPECT_FALSE(s.assign("w")) << "a paused job starts nothing";
  EXPECT_EQ(s.complete(*running, true).kind, Verdict::Accepted) << "what runs may finish";
  s.setJobState(1, JobRunState::Active);
  auto next = s.assign("w");
  ASSERT_TRUE(next);
  auto revoked = s.setJobState(1, JobRunState::Cancelled);
  ASSERT_EQ(revoked.size(), 1u);
  EXPECT_EQ(s.complete(*next, true).kind, Verdict::Rejected);
}

TEST(Scheduler, IdleWorkerRunsAStragglerSpeculativelyAndTheFirstResultWins) {
  Scheduler s;
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addTask(11, 1);
  s.addWorker("slow", 1);
  s.addWorker("idle", 1);
  auto original = s.assign("slow", 0);
  auto quick = s.assign("idle", 0);
  ASSERT_EQ(s.complete(*quick, true, 1.0).kind, Verdict::Accepted);  // tasks take 1 s
  EXPECT_FALSE(s.assign("idle", 1.2)) << "1.2 s is not yet a straggler";
  auto copy = s.assign("idle", 2.0);
  ASSERT_TRUE(copy) << "nothing pending and 2 s > 1.5 x 1 s: a second lease on the straggler";
  EXPECT_EQ(copy->task, 10u);
  EXPECT_EQ(copy->token, 2u);
  EXPECT_EQ(s.liveLeases(10).size(), 2u);
  s.addWorker("third", 1);
  EXPECT_FALSE(s.assign("third", 5.0)) << "one speculative copy per task";
  Verdict first = s.complete(*copy, true, 2.5);
  EXPECT_EQ(first.kind, Verdict::Accepted);
  ASSERT_EQ(first.superseded.size(), 1u);
  EXPECT_EQ(first.superseded[0].leaseId, original->leaseId);
  EXPECT_EQ(s.complete(*original, true, 3.0).kind, Verdict::Rejected) << "the straggler's result comes too late";
}

TEST(Scheduler, FailedSpeculativeCopyLeavesTheOriginalRunning) {
  Scheduler s;
  s.addJob(1, 0);
  s.addTask(10, 1);
  s.addTask(11, 1);
  s.addWorker("a", 1);
  s.addWorker("b", 1);
  auto original = s.assign("a", 0);
  s.complete(*s.assign("b", 0), true, 1.0);
  auto copy = s.assign("b", 10.0);
  ASSERT_TRUE(copy);
  EXPECT_EQ(s.complete(*copy, false, 11.0).kind, Verdict::Retrying);
  EXPECT_EQ(s.pendingTasks(), 0u) << "not queued again while the original runs";
  EXPECT_EQ(s.complete(*original, true, 12.0).kind, Verdict::Accepted);
}

TEST(Scheduler, TheLastTasksAreNotPrefetchedButGoToTheFirstWorkerFree) {
  Scheduler s;
  s.addJob(1, 0);
  for (TaskId t = 10; t < 14; ++t) s.addTask(t, 1);
  s.addWorker("a", 2);
  s.addWorker("b", 2);
  auto a1 = s.assign("a");
  auto a2 = s.assign("a");
  ASSERT_TRUE(a1 && a2) << "3 pending for 2 workers: a prefetches one";
  auto b1 = s.assign("b");
  ASSERT_TRUE(b1);
  EXPECT_FALSE(s.assign("b")) << "1 pending for 2 workers: no prefetch, b has a free slot all the same";
  ASSERT_EQ(s.complete(*a1, true).kind, Verdict::Accepted);
  EXPECT_FALSE(s.assign("a")) << "a still renders its prefetched task";
  ASSERT_EQ(s.complete(*b1, true).kind, Verdict::Accepted);
  auto last = s.assign("b");
  ASSERT_TRUE(last) << "the last task goes to the worker holding nothing";
  EXPECT_EQ(last->task, 13u);
}

TEST(Scheduler, PriorityChangeReordersPendingJobs) {
  Scheduler s;
  s.addJob(1, 5);
  s.addJob(2, 0);
  s.addTask(10, 1);
  s.addTask(20, 2);
  s.addWorker("w", 1);
  s.setPriority(2, 9);
  auto lease = s.assign("w");
  ASSERT_TRUE(lease);
  EXPECT_EQ(lease->job, 2u) << "job 2 now outranks job 1";
}

TEST(Scheduler, RetriedTaskRunsAgainWithRenewedRetriesAndRisingToken) {
  Scheduler s;
  s.addJob(1, 0, 0);  // no retries: the first failure fails the task
  s.addTask(10, 1);
  s.addWorker("w", 1);
  auto first = s.assign("w");
  ASSERT_TRUE(first);
  ASSERT_EQ(s.complete(*first, false).kind, Verdict::Failed);
  EXPECT_FALSE(s.assign("w")) << "a failed task is not offered";
  s.retryTask(10, 1, 1);
  auto second = s.assign("w");
  ASSERT_TRUE(second);
  EXPECT_EQ(second->task, 10u);
  EXPECT_EQ(second->token, 2u) << "attempts go on counting";
  s.retryTask(10, 1, 2);  // leased already: not queued twice
  EXPECT_EQ(s.pendingTasks(), 0u);
  EXPECT_EQ(s.complete(*second, true).kind, Verdict::Accepted);
}

TEST(Scheduler, RetryOfATaskItNeverHadQueuesIt) {
  Scheduler s;  // a failed task restored after a restart is not added to the scheduler
  s.addJob(1, 0);
  s.retryTask(10, 1, 4);
  s.addWorker("w", 1);
  auto lease = s.assign("w");
  ASSERT_TRUE(lease);
  EXPECT_EQ(lease->token, 5u);
}

// Dispatch asks only about the workers something changed for: a turn where nothing did costs
// nothing, whatever the fleet's size.
TEST(Scheduler, CandidatesAreTheFreeWorkersSomethingChangedFor) {
  Scheduler s;
  s.addJob(1, 0);
  for (TaskId t = 10; t < 14; ++t) s.addTask(t, 1);
  s.addWorker("a", 1);
  s.addWorker("b", 1);
  s.addWorker("c", 1);
  EXPECT_EQ(s.takeCandidates(), (std::vector<WorkerId>{"a", "b", "c"})) << "joined, with a free slot";
  EXPECT_TRUE(s.takeCandidates().empty()) << "taken: nothing changed since";
  const auto a = s.assign("a"), b = s.assign("b"), c = s.assign("c");
  ASSERT_TRUE(a && b && c);
  EXPECT_TRUE(s.takeCandidates().empty()) << "every slot taken";

  ASSERT_EQ(s.complete(*b, true).kind, Verdict::Accepted);
  EXPECT_EQ(s.takeCandidates(), std::vector<WorkerId>{"b"}) << "its result freed a slot";
  const auto b2 = s.assign("b");
  ASSERT_TRUE(b2);
  ASSERT_EQ(s.complete(*a, true).kind, Verdict::Accepted);
  ASSERT_EQ(s.complete(*b2, true).kind, Verdict::Accepted);
  EXPECT_EQ(s.takeCandidates(), (std::vector<WorkerId>{"a", "b"}));
  EXPECT_TRUE(s.takeCandidates().empty());

  s.addTask(20, 1);
  EXPECT_EQ(s.takeCandidates(), (std::vector<WorkerId>{"a", "b"})) << "a task queued: every free worker, c holds its one";
  s.reconsiderAll();
  EXPECT_EQ(s.takeCandidates(), (std::vector<WorkerId>{"a", "b"})) << "asked to: every free worker again";
  s.removeWorker("c");
  EXPECT_EQ(s.takeCandidates(), (std::vector<WorkerId>{"a", "b"})) << "c's task queued again, and c gone";
  EXPECT_EQ(s.leasesOf("c").size(), 0u);
}

TEST(Scheduler, AWorkerWhoseLeaseExpiredIsACandidateOnlyWithinItsHalvedSlots) {
  Scheduler s;
  s.addJob(1, 0);
  for (TaskId t = 10; t < 20; ++t) s.addTask(t, 1);
  s.addWorker("w", 2);
  s.addWorker("other", 2);  // so the queue is longer than the workers: prefetch is allowed
  ASSERT_EQ(s.takeCandidates().size(), 2u);
  const auto first = s.assign("w");
  ASSERT_TRUE(first);
  s.leaseExpired("w");
  EXPECT_TRUE(s.takeCandidates().empty()) << "one slot in use of the one it may use now";
  EXPECT_EQ(s.leasesOf("w").size(), 1u);
  ASSERT_EQ(s.complete(*first, true).kind, Verdict::Accepted);
  EXPECT_EQ(s.takeCandidates(), std::vector<WorkerId>{"w"}) << "accepted: both slots again";
  EXPECT_TRUE(s.assign("w") && s.assign("w"));
}
