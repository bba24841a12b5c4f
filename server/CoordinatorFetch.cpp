// ribfarm fetch: the files a job wrote (its frames and its video) read back over the
// coordinator's socket, so a client needs no shared filesystem. Only files the job's records
// name are served, by their name relative to the job's output directory, never a path the
// client makes up.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Coordinator.h"

namespace ribfarm::server {
namespace fs = std::filesystem;
namespace v1 = ribfarm::v1;

namespace {

constexpr uint64_t kFetchChunkBytes = uint64_t(4) << 20;  // well under ZeroMQ's and protobuf's limits

}  // namespace

void Coordinator::fetch(const std::string& peer, const v1::FetchRequest& r) {
  v1::Envelope out;
  v1::FetchReply* answer = out.mutable_fetched();
  answer->set_job_id(r.job_id());
  std::optional<StoredJob> stored;  // a finished job, read back from the database
  const JobState* job = jobOf(r.job_id());
  if (!job && (stored = storedJob(r.job_id()))) job = &stored->job;
  if (!job) {
    answer->set_error("no job " + std::to_string(r.job_id()));
    reply(peer, std::move(out));
    return;
  }
  // name -> file on this host: every written frame file, then the finished video.
  std::vector<std::pair<std::string, std::string>> files;
  const fs::path outDir = job->record.outDir.empty() ? "." : job->record.outDir;
  for (const auto& [number, frame] : job->frames) {
    if (frame.record.state != "done") continue;
    std::istringstream lines(frame.record.written);
    for (std::string file; std::getline(lines, file);)
      if (!file.empty()) files.emplace_back(fs::path(file).lexically_relative(outDir).string(), file);
  }
  if (job->record.state == "done" && !job->record.video.empty() && fs::exists(job->record.video))
    files.emplace_back(fs::path(job->record.video).filename().string(), job->record.video);

  std::error_code ec;
  if (r.name().empty()) {
    for (const auto& [name, path] : files) {
      v1::FetchedFile* f = answer->add_files();
      f->set_name(name);
      f->set_size(uint64_t(fs::file_size(path, ec)));
      if (ec) answer->set_error(path + ": " + ec.message());
    }
    reply(peer, std::move(out));
    return;
  }
  auto it = std::find_if(files.begin(), files.end(), [&](const auto& f) { return f.first == r.name(); });
  if (it == files.end()) {
    answer->set_error("job " + std::to_string(r.job_id()) + " has no file \"" + r.name() + "\"");
    reply(peer, std::move(out));
    return;
  }
  const uint64_t size = uint64_t(fs::file_size(it->second, ec));
  std::ifstream in(it->second, std::ios::binary);
  if (ec || !in) {
    answer->set_error(it->second + ": cannot read" + (ec ? ": " + ec.message() : std::string()));
    reply(peer, std::move(out));
    return;
  }
  const uint64_t offset = std::min(r.offset(), size);
  const uint64_t want = std::min(size - offset, r.max_bytes() ? std::min(r.max_bytes(), kFetchChunkBytes) : kFetchChunkBytes);
  std::string data(want, '\0');
  in.seekg(std::streamoff(offset));
  in.read(data.data(), std::streamsize(want));
  if (uint64_t(in.gcount()) != want) {
    answer->set_error(it->second + ": short read at byte " + std::to_string(offset + uint64_t(in.gcount())));
    reply(peer, std::move(out));
    return;
  }
  v1::FetchedFile* f = answer->add_files();
  f->set_name(it->first);
  f->set_size(size);
  f->set_offset(offset);
  f->set_data(std::move(data));
  reply(peer, std::move(out));
}

}  // namespace ribfarm::server
