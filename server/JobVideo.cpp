#include "server/JobVideo.h"

#include "server/FrameOutputs.h"

namespace ribfarm::server {

namespace {

// The image a frame's video shows: the first file it wrote.
std::optional<std::string> videoImage(const FrameRecord& frame) {
  if (frame.state != FrameState::Done) return std::nullopt;
  const std::vector<std::string> files = writtenFiles(frame);
  if (files.empty()) return std::nullopt;
  return files.front();
}

}  // namespace

JobProgress jobProgress(const JobRecord& job, const FrameTally& frames) {
  if (job.finished() || job.receiving || !frames.allEnded()) return JobProgress::Continues;
  return !frames.failed && !job.video.empty() ? JobProgress::FinishVideo : JobProgress::Ends;
}

VideoStart videoStart(const JobEntry& job, int frame) {
  VideoStart start;
  for (const auto& [number, entry] : job.frames) {
    start.frames.push_back(number);
    if (number == frame) continue;
    if (auto image = videoImage(entry.record)) start.written.emplace_back(number, *image);
  }
  // The scene's frame rate, else the default.
  if (!job.frames.empty())
    if (const auto& first = job.frames.begin()->second.outputs)
      start.options.fps = videoFrameRate(*first).value_or(start.options.fps);
  return start;
}

std::pair<int, std::string> firstFrameImage(const JobEntry& job) {
  const auto& [number, first] = *job.frames.begin();
  const std::vector<std::string> files = writtenFiles(first.record);
  return {number, files.empty() ? std::string() : files.front()};
}

}  // namespace ribfarm::server
