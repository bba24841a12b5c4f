#include "server/StreamIntake.h"

#include <algorithm>
#include <iterator>

namespace ribfarm::server {

void OpenStream::stored() {
  for (IntakeFrame& f : unstored) storing.push_back(std::move(f));
  unstored.clear();
}

StreamIntake::StreamIntake(JobLimits limits) : limits_(limits) {}

std::vector<std::string> StreamIntake::take(std::vector<RawRibStream> pieces) {
  std::vector<std::string> logs;
  for (RawRibStream& piece : pieces) {
    OpenStream& open = streams_[piece.id];
    if (!open.intake) {  // a raw stream brings no files: its archives are inline or absent
      open.sourceName = "<stream " + piece.peer + ">";
      open.intake = std::make_unique<IntakeStream>(
          open.sourceName, "", [](const std::string&) { return std::optional<std::string>(); }, limits_);
    }
    if (piece.error.empty()) {
      for (IntakeFrame& f : open.intake->feed(piece.rib)) open.unstored.push_back(std::move(f));
      if (piece.ended)
        for (IntakeFrame& f : open.intake->finish()) open.unstored.push_back(std::move(f));
    } else {
      logs.push_back("RIB stream from " + piece.peer + ": " + piece.error);
    }
    if (piece.ended || !piece.error.empty()) open.end = std::move(piece);
  }
  return logs;
}

bool StreamIntake::feeds(JobId job) const {
  return std::any_of(streams_.begin(), streams_.end(), [&](const auto& s) { return s.second.job == job; });
}

std::vector<EndedStream> StreamIntake::committed() {
  std::vector<EndedStream> ended;
  for (auto it = streams_.begin(); it != streams_.end();) {
    OpenStream& open = it->second;
    open.storing.clear();
    if (!open.ending) {
      ++it;
      continue;
    }
    ended.push_back({std::move(*open.end), open.job});
    it = streams_.erase(it);
  }
  return ended;
}

void StreamIntake::rolledBack(const std::function<bool(JobId)>& jobKept, double retryAt) {
  for (auto& [id, open] : streams_) {
    open.unstored.insert(open.unstored.begin(), std::make_move_iterator(open.storing.begin()),
                         std::make_move_iterator(open.storing.end()));
    open.storing.clear();
    open.ending = false;
    if (!jobKept(open.job)) {
      open.job = 0;
      open.heldUntil = retryAt;
    }
  }
}

std::string streamAnswer(const EndedStream& ended, const std::string& jobError) {
  if (!ended.end.error.empty()) return "error: " + ended.end.error;
  const std::string id = std::to_string(ended.job);
  return jobError.empty() ? "job " + id + " submitted" : "job " + id + " failed: " + jobError;
}

}  // namespace ribfarm::server
