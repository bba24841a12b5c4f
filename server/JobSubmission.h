#pragma once
// A job's record from what was submitted, without sockets, clocks or files: the submission
// (the CLI) wins, then Option "ribfarm" in the RIB (name, priority, buckets, outdir), then
// its structure comments (##Scene names the job, ##Frames is the count expected). What the
// coordinator checks against its disks and its other jobs (output roots, owners, writable
// directories) it checks after this.
#include <optional>
#include <string>

#include "proto/ribfarm.pb.h"
#include "server/FrameTiling.h"
#include "server/JobIntake.h"
#include "server/StateStore.h"

namespace ribfarm::server {

struct JobDraft {
  JobRecord record;  // no id yet; its state and error are not set
  std::optional<Grid> grid;  // tiles per frame when the job says; else auto
  int expectedFrames = 0;
  std::string error;  // the first reason the job fails at intake, or ""
};

// `error`: the intake's (the RIB could not be read), kept before any of the draft's own.
// `defaultRetries`: the coordinator's; `now`: seconds since the epoch, the job's creation.
JobDraft draftJob(const ribfarm::v1::JobSubmit& submitted, const RibJobSettings& rib, int defaultRetries, double now,
                  std::string error);

}  // namespace ribfarm::server
