#include "server/JobSubmission.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "farm/JobPaths.h"

namespace ribfarm::server {
namespace fs = std::filesystem;

JobDraft draftJob(const ribfarm::v1::JobSubmit& submitted, const RibJobSettings& rib, int defaultRetries, double now,
                  std::string error) {
  ribfarm::v1::JobSubmit s = submitted;
  JobDraft draft;
  JobRecord& record = draft.record;
  record.sourceName = s.source_name().empty() ? "<stdin>" : s.source_name();
  const auto& options = rib.options;
  if (s.name().empty() && options.count("name")) s.set_name(options.at("name"));
  if (s.name().empty() && rib.structure.count("Scene")) s.set_name(rib.structure.at("Scene"));
  if (s.priority() == 0 && options.count("priority")) s.set_priority(std::atoi(options.at("priority").c_str()));
  if ((s.buckets().empty() || s.buckets() == "auto") && options.count("buckets")) s.set_buckets(options.at("buckets"));
  if (options.count("outdir")) {
    if (farm::isSafeRelativePath(options.at("outdir")))
      s.set_out_dir((fs::path(s.out_dir().empty() ? "." : s.out_dir()) / options.at("outdir")).string());
    else if (error.empty())
      error = record.sourceName + ": Option \"ribfarm\" \"outdir\" \"" + options.at("outdir") +
              "\" must be a relative path inside the output directory";
  }
  record.name = s.name().empty() ? (s.source_name().empty() ? "stdin" : s.source_name()) : s.name();
  record.priority = s.priority();
  record.outDir = s.out_dir().empty() ? "." : s.out_dir();
  record.video = s.video();
  record.retries = s.has_retries() && s.retries() >= 0 ? s.retries() : defaultRetries;
  record.created = now;
  record.noop = s.noop();
  // A job's own task time (a 4K frame may need more than the farm's default); 30 days at most.
  if (std::isfinite(s.max_task_seconds()) && s.max_task_seconds() > 0)
    record.taskSeconds = std::min(s.max_task_seconds(), 30.0 * 24 * 3600);
  if (error.empty() && !s.buckets().empty() && s.buckets() != "auto") {
    draft.grid = parseGrid(s.buckets());
    if (!draft.grid) error = "buckets \"" + s.buckets() + "\" is not auto or COLUMNSxROWS like 2x2";
  }
  if (rib.structure.count("Frames")) draft.expectedFrames = std::max(0, std::atoi(rib.structure.at("Frames").c_str()));
  draft.error = std::move(error);
  return draft;
}

}  // namespace ribfarm::server
