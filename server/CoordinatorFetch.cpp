// ribfarm fetch: the files a job wrote (its frames and its video) read back over the
// coordinator's socket, so a client needs no shared filesystem. Only files the job's records
// name are served, by their name relative to the job's output directory, never a path the
// client makes up, and never through a symbolic link at that name.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "server/Coordinator.h"

namespace ribfarm::server {
namespace fs = std::filesystem;
namespace v1 = ribfarm::v1;

namespace {

constexpr uint64_t kFetchChunkBytes = uint64_t(4) << 20;  // well under ZeroMQ's and protobuf's limits

// A job's file opened without following a symbolic link at its name, and only if it is a
// regular file: a link swapped into the output directory must not serve what it points to
// (a secret key, another job's frames).
class JobFile {
 public:
  explicit JobFile(const std::string& path) : fd_(open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC)) {
    struct stat st {};
    if (fd_ < 0)
      error_ = path + (errno == ELOOP ? std::string(": is a symbolic link, not the file the job wrote")
                                      : ": cannot read: " + std::string(std::strerror(errno)));
    else if (fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))
      error_ = path + ": is not a regular file the job wrote";
    else
      size_ = uint64_t(st.st_size);
  }
  ~JobFile() {
    if (fd_ >= 0) close(fd_);
  }
  JobFile(const JobFile&) = delete;
  JobFile& operator=(const JobFile&) = delete;

  const std::string& error() const { return error_; }  // empty when open
  uint64_t size() const { return size_; }
  // `bytes` from `offset`; fewer only at an error.
  std::string read(uint64_t offset, uint64_t bytes) const {
    std::string data(bytes, '\0');
    size_t done = 0;
    while (done < bytes) {
      const ssize_t n = pread(fd_, data.data() + done, bytes - done, off_t(offset + done));
      if (n <= 0) break;
      done += size_t(n);
    }
    data.resize(done);
    return data;
  }

 private:
  int fd_ = -1;
  uint64_t size_ = 0;
  std::string error_;
};

}  // namespace

void Coordinator::fetch(const std::string& peer, const v1::FetchRequest& r) {
  v1::Envelope out;
  v1::FetchReply* answer = out.mutable_fetched();
  answer->set_job_id(r.job_id());
  std::optional<JobBook> stored;  // a finished job, read back from the database
  const JobEntry* job = book_.job(r.job_id());
  if (!job && (stored = storedJob(r.job_id()))) job = stored->job(r.job_id());
  if (!job) {
    answer->set_error("no job " + std::to_string(r.job_id()));
    reply(peer, std::move(out));
    return;
  }
  // name -> file on this host: every written frame file, then the finished video.
  std::vector<std::pair<std::string, std::string>> files;
  const fs::path outDir = job->record.outDir.empty() ? "." : job->record.outDir;
  for (const auto& [number, frame] : job->frames) {
    if (frame.record.state != FrameState::Done) continue;
    for (const std::string& file : writtenFiles(frame.record))
      files.emplace_back(fs::path(file).lexically_relative(outDir).string(), file);
  }
  if (job->record.state == JobState::Done && !job->record.video.empty() && fs::exists(job->record.video))
    files.emplace_back(fs::path(job->record.video).filename().string(), job->record.video);

  if (r.name().empty()) {
    for (const auto& [name, path] : files) {
      const JobFile file(path);
      v1::FetchedFile* f = answer->add_files();
      f->set_name(name);
      f->set_size(file.size());
      if (!file.error().empty()) answer->set_error(file.error());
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
  const JobFile file(it->second);
  if (!file.error().empty()) {
    answer->set_error(file.error());
    reply(peer, std::move(out));
    return;
  }
  const uint64_t size = file.size();
  const uint64_t offset = std::min(r.offset(), size);
  const uint64_t want = std::min(size - offset, r.max_bytes() ? std::min(r.max_bytes(), kFetchChunkBytes) : kFetchChunkBytes);
  std::string data = file.read(offset, want);
  if (data.size() != want) {
    answer->set_error(it->second + ": short read at byte " + std::to_string(offset + data.size()));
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
