// A job's record from its submission without sockets, clocks or files: what the command line
// says wins over Option "ribfarm", which wins over the RIB's ## comments; a bad outdir or
// bucket grid fails the job, after an intake error that came first.
#include <gtest/gtest.h>

#include <cmath>

#include "server/JobSubmission.h"

using namespace ribfarm::server;
namespace v1 = ribfarm::v1;

namespace {

RibJobSettings ribSettings(std::map<std::string, std::string> options, std::map<std::string, std::string> structure = {}) {
  return {std::move(options), std::move(structure)};
}

}  // namespace

TEST(JobSubmission, TheSubmissionWinsThenTheRibsOptionThenItsComments) {
  v1::JobSubmit s;
  s.set_source_name("scene.rib");
  const RibJobSettings rib = ribSettings({{"name", "from option"}, {"priority", "7"}, {"buckets", "3x2"}},
                                         {{"Scene", "from comment"}, {"Frames", "24"}});
  JobDraft fromRib = draftJob(s, rib, 3, 1000, {});
  EXPECT_EQ(fromRib.error, "");
  EXPECT_EQ(fromRib.record.name, "from option");
  EXPECT_EQ(fromRib.record.priority, 7);
  EXPECT_EQ(fromRib.grid, (Grid{3, 2}));
  EXPECT_EQ(fromRib.expectedFrames, 24);
  EXPECT_EQ(fromRib.record.created, 1000);
  EXPECT_EQ(fromRib.record.sourceName, "scene.rib");

  s.set_name("from cli");
  s.set_priority(2);
  s.set_buckets("1x4");
  JobDraft fromCli = draftJob(s, rib, 3, 1000, {});
  EXPECT_EQ(fromCli.record.name, "from cli");
  EXPECT_EQ(fromCli.record.priority, 2);
  EXPECT_EQ(fromCli.grid, (Grid{1, 4}));

  EXPECT_EQ(draftJob(v1::JobSubmit(), ribSettings({}, {{"Scene", "from comment"}}), 3, 0, {}).record.name, "from comment");
}

TEST(JobSubmission, WithoutANameAJobIsNamedByItsSource) {
  v1::JobSubmit s;
  JobDraft unnamed = draftJob(s, {}, 3, 0, {});
  EXPECT_EQ(unnamed.record.name, "stdin");
  EXPECT_EQ(unnamed.record.sourceName, "<stdin>");
  EXPECT_EQ(unnamed.record.outDir, ".");
  s.set_source_name("<stream 127.0.0.1:4000>");
  EXPECT_EQ(draftJob(s, {}, 3, 0, {}).record.name, "<stream 127.0.0.1:4000>");
}

TEST(JobSubmission, AutoBucketsLeaveTheGridToTheFarm) {
  v1::JobSubmit s;
  s.set_buckets("auto");
  EXPECT_EQ(draftJob(s, {}, 3, 0, {}).grid, std::nullopt);
  EXPECT_EQ(draftJob(s, ribSettings({{"buckets", "2x2"}}), 3, 0, {}).grid, (Grid{2, 2})) << "auto defers to the RIB";
}

TEST(JobSubmission, OutdirIsARelativePathInsideTheOutputDirectory) {
  v1::JobSubmit s;
  s.set_source_name("a.rib");
  s.set_out_dir("/renders");
  EXPECT_EQ(draftJob(s, ribSettings({{"outdir", "shot1"}}), 3, 0, {}).record.outDir, "/renders/shot1");
  for (const char* bad : {"/etc", "../up", "a/../../b"}) {
    JobDraft draft = draftJob(s, ribSettings({{"outdir", bad}}), 3, 0, {});
    EXPECT_EQ(draft.error, std::string("a.rib: Option \"ribfarm\" \"outdir\" \"") + bad +
                               "\" must be a relative path inside the output directory");
    EXPECT_EQ(draft.record.outDir, "/renders");
  }
}

TEST(JobSubmission, ABadGridFailsTheJobUnlessAnEarlierErrorDid) {
  v1::JobSubmit s;
  s.set_buckets("3by3");
  EXPECT_EQ(draftJob(s, {}, 3, 0, {}).error, "buckets \"3by3\" is not auto or COLUMNSxROWS like 2x2");
  JobDraft intakeFailed = draftJob(s, ribSettings({{"outdir", "/x"}}), 3, 0, "scene.rib:3: WorldBegin: bad");
  EXPECT_EQ(intakeFailed.error, "scene.rib:3: WorldBegin: bad") << "the intake's error is kept first";
  EXPECT_EQ(intakeFailed.grid, std::nullopt);
}

TEST(JobSubmission, RetriesAndTaskSecondsAreTheJobsOwnWithinBounds) {
  v1::JobSubmit s;
  EXPECT_EQ(draftJob(s, {}, 3, 0, {}).record.retries, 3) << "the coordinator's default";
  s.set_retries(0);
  EXPECT_EQ(draftJob(s, {}, 3, 0, {}).record.retries, 0);
  s.set_retries(-1);
  EXPECT_EQ(draftJob(s, {}, 5, 0, {}).record.retries, 5);
  s.set_max_task_seconds(90);
  EXPECT_EQ(draftJob(s, {}, 3, 0, {}).record.taskSeconds, 90);
  s.set_max_task_seconds(1e12);
  EXPECT_EQ(draftJob(s, {}, 3, 0, {}).record.taskSeconds, 30.0 * 24 * 3600) << "30 days at most";
  for (double ignored : {0.0, -4.0, std::nan("")}) {
    s.set_max_task_seconds(ignored);
    EXPECT_EQ(draftJob(s, {}, 3, 0, {}).record.taskSeconds, 0) << ignored;
  }
}

TEST(JobSubmission, ANegativeFrameCountIsNone) {
  EXPECT_EQ(draftJob(v1::JobSubmit(), ribSettings({}, {{"Frames", "-5"}}), 3, 0, {}).expectedFrames, 0);
}
