// Storage pauses without sockets or disks: the text clients read names what failed and what
// to do, the first cause stays, a finished job is not paused, and the pause ends cleanly.
#include <gtest/gtest.h>

#include "server/StoragePause.h"

using namespace ribfarm::server;

namespace {

JobRecord running(JobId id) {
  JobRecord r;
  r.id = id;
  r.state = JobState::Running;
  return r;
}

}  // namespace

TEST(StoragePause, SaysWhatFailedAndWhatToDo) {
  const std::pair<std::string, std::string> causes[] = {
      {"frame 1: cannot write /out: No space left on device", "free space"},
      {"/state/state.sqlite: database or disk is full", "free space"},
      {"video /v/m.mp4: cannot write /v: Disk quota exceeded", "free space"},
      {"frame 3: cannot write /out: Read-only file system", "make it writable"},
      {"tile of task 9 (frame 1): cannot write /t: Permission denied", "make it writable"},
      {"/state/state.sqlite: disk I/O error", "fix it"},
  };
  for (const auto& [what, advice] : causes) {
    JobRecord job = running(7);
    pauseForStorage(job, what);
    EXPECT_TRUE(pausedForStorage(job));
    EXPECT_EQ(job.state, JobState::Paused);
    EXPECT_EQ(shownError(job), "paused: " + what + "; " + advice + ", then: ribfarm resume 7");
    EXPECT_EQ(job.error, "") << "the pause is not the job's error";
  }
}

TEST(StoragePause, TheFirstCauseStays) {
  JobRecord job = running(2);
  pauseForStorage(job, "frame 1: cannot write /out: No space left on device");
  pauseForStorage(job, "frame 2: cannot write /out: No space left on device");
  EXPECT_NE(shownError(job).find("frame 1:"), std::string::npos) << shownError(job);
  EXPECT_EQ(shownError(job).find("frame 2:"), std::string::npos) << shownError(job);
}

TEST(StoragePause, AFinishedJobIsNotPaused) {
  for (JobState end : {JobState::Done, JobState::Failed, JobState::Cancelled}) {
    JobRecord job = running(3);
    job.state = end;
    pauseForStorage(job, "frame 1: cannot write /out: No space left on device");
    EXPECT_EQ(job.state, end);
    EXPECT_FALSE(pausedForStorage(job));
  }
}

TEST(StoragePause, ClearedTheJobShowsItsOwnError) {
  JobRecord job = running(5);
  pauseForStorage(job, "frame 1: cannot write /out: No space left on device");
  clearStoragePause(job);
  EXPECT_FALSE(pausedForStorage(job));
  EXPECT_EQ(shownError(job), "");
  pauseForStorage(job, "frame 2: cannot write /out: Read-only file system");
  EXPECT_NE(shownError(job).find("frame 2:"), std::string::npos) << "a later pause has its own cause";
}
