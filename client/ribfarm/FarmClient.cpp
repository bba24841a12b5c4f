#include "FarmClient.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "BlobHash.h"
#include "JobPaths.h"
#include "Wire.h"

namespace ribfarm::client {
namespace v1 = ribfarm::v1;
namespace fs = std::filesystem;

FarmClient::FarmClient(std::string endpoint, std::chrono::milliseconds timeout)
    : endpoint_(std::move(endpoint)), timeout_(timeout) {}

std::optional<v1::Envelope> FarmClient::call(v1::Envelope request) {
  return farm::callCoordinator(context_, endpoint_, std::move(request), timeout_);
}

std::optional<v1::Reply> FarmClient::submit(const v1::JobSubmit& job) {
  v1::Envelope e;
  *e.mutable_submit() = job;
  auto answer = call(std::move(e));
  if (!answer || !answer->has_reply()) return std::nullopt;
  return answer->reply();
}

std::optional<v1::JobList> FarmClient::jobs(uint64_t job) {
  v1::Envelope e;
  e.mutable_status()->set_job_id(job);
  auto answer = call(std::move(e));
  if (!answer || !answer->has_jobs()) return std::nullopt;
  return answer->jobs();
}

std::optional<v1::WorkerList> FarmClient::workers() {
  v1::Envelope e;
  e.mutable_list_workers();
  auto answer = call(std::move(e));
  if (!answer || !answer->has_workers()) return std::nullopt;
  return answer->workers();
}

std::optional<v1::Reply> FarmClient::control(uint64_t job, v1::JobControl::Action action) {
  v1::Envelope e;
  e.mutable_control()->set_job_id(job);
  e.mutable_control()->set_action(action);
  auto answer = call(std::move(e));
  if (!answer || !answer->has_reply()) return std::nullopt;
  return answer->reply();
}

JobSource readJobSource(const std::string& path) {
  JobSource source;
  if (path == "-") {
    source.sourceName = "<stdin>";
    char buffer[1 << 16];
    ssize_t n;
    while ((n = read(STDIN_FILENO, buffer, sizeof buffer)) > 0) source.rib.append(buffer, size_t(n));
    if (n < 0) source.error = std::string("<stdin>: ") + std::strerror(errno);
    return source;
  }
  source.sourceName = path;
  auto rib = farm::readWholeFile(path);
  if (!rib) {
    source.error = path + ": cannot read the file";
    return source;
  }
  source.rib = std::move(*rib);
  const fs::path root = fs::path(path).parent_path();
  farm::ReferenceScanner scanner = farm::scanRib(source.rib, path);
  auto fromDisk = [&](const std::string& relative) { return farm::readWholeFile((root / relative).string()); };
  for (const std::string& file : farm::referencedFiles(scanner.references(), scanner.searchPaths(), "", fromDisk))
    if (auto contents = fromDisk(file)) source.files.emplace_back(file, std::move(*contents));
  return source;
}

}  // namespace ribfarm::client
