// The states' and outcomes' texts are what the state database held before they were enums,
// so every old row parses, and nothing else parses.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "server/WorkStates.h"

using namespace ribfarm::server;

TEST(WorkStates, JobStatesReadAsTheTextsStoredBefore) {
  std::vector<std::string> texts;
  for (JobState s : kJobStates) {
    texts.emplace_back(toText(s));
    EXPECT_EQ(parseJobState(toText(s)), s) << toText(s);
  }
  EXPECT_EQ(texts, (std::vector<std::string>{"queued", "running", "paused", "done", "failed", "cancelled"}));
  EXPECT_EQ(parseJobState("Done"), std::nullopt);
  EXPECT_EQ(parseJobState("pending"), std::nullopt);  // a task's state, never a job's
  EXPECT_EQ(parseJobState(""), std::nullopt);
}

TEST(WorkStates, TaskStatesReadAsTheTextsStoredBefore) {
  std::vector<std::string> texts;
  for (TaskState s : kTaskStates) {
    texts.emplace_back(toText(s));
    EXPECT_EQ(parseTaskState(toText(s)), s) << toText(s);
  }
  EXPECT_EQ(texts, (std::vector<std::string>{"pending", "done", "failed", "cancelled"}));
  // A frame's "running" is what status says of it while its tasks run; it is never stored.
  EXPECT_EQ(parseTaskState("running"), std::nullopt);
  EXPECT_EQ(parseTaskState("done "), std::nullopt);
}

TEST(WorkStates, AttemptOutcomesReadAsTheTextsStoredBefore) {
  std::vector<std::string> texts;
  for (AttemptOutcome o : kAttemptOutcomes) {
    texts.emplace_back(toText(o));
    EXPECT_EQ(parseAttemptOutcome(toText(o)), o) << toText(o);
  }
  EXPECT_EQ(texts, (std::vector<std::string>{"running", "done", "failed", "lost", "superseded", "cancelled"}));
  EXPECT_EQ(parseAttemptOutcome("rejected"), std::nullopt);  // a rejected result's lease goes on
}

TEST(WorkStates, OnlyDoneFailedAndCancelledJobsAreFinished) {
  std::vector<std::string> finishedOnes;
  for (JobState s : kJobStates)
    if (finished(s)) finishedOnes.emplace_back(toText(s));
  EXPECT_EQ(finishedOnes, (std::vector<std::string>{"done", "failed", "cancelled"}));
}
