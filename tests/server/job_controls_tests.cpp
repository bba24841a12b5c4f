// Cancel, pause and resume refused without sockets or clocks: a request without an action
// (ACTION_UNSPECIFIED, what an unset field reads as) or with an unknown one does nothing to
// its job, nor does one for a job that is not there or has ended.
#include <gtest/gtest.h>

#include "server/JobControls.h"

using namespace ribfarm::server;
namespace v1 = ribfarm::v1;

namespace {

v1::JobControl request(uint64_t job, int action) {
  v1::JobControl c;
  c.set_job_id(job);
  c.set_action(static_cast<v1::JobControl::Action>(action));
  return c;
}

}  // namespace

TEST(JobControls, ARequestWithoutAnActionIsRefused) {
  EXPECT_EQ(v1::JobControl::ACTION_UNSPECIFIED, 0) << "an unset action must not name one";
  EXPECT_EQ(controlRefusal(v1::JobControl(), JobState::Running), "job 0: the request names no action (cancel, pause, resume, retry a frame, set the priority)");
  EXPECT_EQ(controlRefusal(request(4, v1::JobControl::ACTION_UNSPECIFIED), JobState::Queued),
            "job 4: the request names no action (cancel, pause, resume, retry a frame, set the priority)");
}

TEST(JobControls, AnUnknownActionIsRefused) {
  EXPECT_EQ(controlRefusal(request(4, 7), JobState::Queued), "job 4: unknown action 7");
  EXPECT_EQ(controlRefusal(request(4, -1), JobState::Queued), "job 4: unknown action -1");
}

TEST(JobControls, AJobThatIsNotThereOrHasEndedIsLeftAlone) {
  EXPECT_EQ(controlRefusal(request(9, v1::JobControl::CANCEL), std::nullopt), "no job 9");
  EXPECT_EQ(controlRefusal(request(9, v1::JobControl::PAUSE), JobState::Done), "job 9 is already done");
  EXPECT_EQ(controlRefusal(request(9, v1::JobControl::RESUME), JobState::Failed), "job 9 is already failed");
  EXPECT_EQ(controlRefusal(request(9, v1::JobControl::CANCEL), JobState::Cancelled), "job 9 is already cancelled");
  EXPECT_EQ(controlRefusal(request(9, v1::JobControl::ACTION_UNSPECIFIED), std::nullopt),
            "job 9: the request names no action (cancel, pause, resume, retry a frame, set the priority)")
      << "the action is looked at before the job";
}

TEST(JobControls, EveryActionAppliesToAnUnfinishedJob) {
  for (int action : {int(v1::JobControl::CANCEL), int(v1::JobControl::PAUSE), int(v1::JobControl::RESUME)})
    for (JobState state : {JobState::Queued, JobState::Running, JobState::Paused})
      EXPECT_EQ(controlRefusal(request(2, action), state), "") << action << " " << toText(state);
}

TEST(JobControls, OnlyAFailedFrameIsRetried) {
  v1::JobControl c = request(3, v1::JobControl::RETRY_FRAME);
  c.set_frame(7);
  EXPECT_EQ(retryRefusal(c, std::nullopt), "job 3 has no frame 7");
  EXPECT_EQ(retryRefusal(c, FrameState::Done), "job 3 frame 7 is done: only a failed frame is retried");
  EXPECT_EQ(retryRefusal(c, FrameState::Pending), "job 3 frame 7 is pending: only a failed frame is retried");
  EXPECT_EQ(retryRefusal(c, FrameState::Failed), "");
  EXPECT_EQ(controlRefusal(c, JobState::Failed), "job 3 is already failed") << "an ended job's frames stay as they are";
}
