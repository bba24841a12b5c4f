#include "client/farmclient/FarmClient.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>

#include "farm/BlobHash.h"
#include "farm/JobPaths.h"
#include "proto/Endpoint.h"
#include "proto/Wire.h"
#include "renderer/slcomp/Compiler.h"

namespace ribfarm::farmclient {
namespace v1 = ribfarm::v1;
namespace fs = std::filesystem;

FarmClient::FarmClient(std::string endpoint, std::chrono::milliseconds timeout)
    : endpoint_(std::move(endpoint)), endpoints_(proto::splitEndpoints(endpoint_)), timeout_(timeout) {}

std::optional<v1::Envelope> FarmClient::call(v1::Envelope request, bool resend) {
  failure_ = {};
  std::vector<std::string> order;
  if (!leader_.empty()) order.push_back(leader_);
  order.insert(order.end(), endpoints_.begin(), endpoints_.end());
  std::set<std::string> asked;
  for (size_t i = 0; i < order.size(); ++i) {
    const std::string at = order[i];
    if (!asked.insert(at).second) continue;
    auto answer = proto::callCoordinator(context_, at, request, timeout_, curve_ ? &*curve_ : nullptr, &failure_);
    if (answer && answer->has_not_leader()) {
      // A standby acted on nothing: the request goes to the leader it names, then on.
      const std::string& leader = answer->not_leader().leader();
      if (!leader.empty() && !asked.count(leader)) order.insert(order.begin() + long(i) + 1, leader);
      failure_ = {proto::ConnectFailure::kNoAnswer,
                  "the coordinator at " + at + " stands by: " + answer->not_leader().reason()};
      if (leader_ == at) leader_.clear();
      continue;
    }
    if (answer) {
      leader_ = at;
      return answer;
    }
    if (leader_ == at) leader_.clear();
    if (!resend && failure_.kind == proto::ConnectFailure::kNoAnswer) return std::nullopt;
  }
  return std::nullopt;
}

std::optional<v1::Reply> FarmClient::submit(const v1::JobSubmit& job) {
  v1::Envelope e;
  *e.mutable_submit() = job;
  auto answer = call(std::move(e), false);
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

std::optional<v1::FetchReply> FarmClient::fetch(uint64_t job, const std::string& name, uint64_t offset, uint64_t maxBytes) {
  v1::Envelope e;
  v1::FetchRequest* r = e.mutable_fetch();
  r->set_job_id(job);
  r->set_name(name);
  r->set_offset(offset);
  r->set_max_bytes(maxBytes);
  auto answer = call(std::move(e));
  if (!answer || !answer->has_fetched()) return std::nullopt;
  return answer->fetched();
}

namespace {

// The compiler's errors for the shading-language sources a job ships, so that a shader that
// does not compile fails the submission, not once on every worker. Empty when all compile.
std::string shaderErrors(const std::vector<std::pair<std::string, std::string>>& files, const fs::path& root) {
  std::string errors;
  slcomp::CompileOptions options;
  options.preprocessor.read = [&](const fs::path& p) { return slcomp::readSourceFile(p.is_absolute() ? p : root / p); };
  for (const auto& [name, text] : files) {
    if (!name.ends_with(".sl")) continue;
    auto c = slcomp::compileSource(root / name, text, options);
    if (c->ok()) continue;
    errors += (errors.empty() ? "" : "\n") + (root / name).string() + " does not compile:";
    for (const slcomp::Diagnostic& d : c->diagnostics.all())
      if (d.level == slcomp::DiagnosticLevel::Error) errors += "\n" + d.format();
  }
  return errors;
}

}  // namespace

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
  source.error = shaderErrors(source.files, root);
  return source;
}

std::optional<std::string> streamRib(const std::string& host, int port, const std::string& rib, std::string& error) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0) {
    error = host + ": " + gai_strerror(rc);
    return std::nullopt;
  }
  int fd = -1;
  for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    fd = socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd >= 0 && connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0) {
    error = host + ":" + std::to_string(port) + ": " + std::strerror(errno);
    return std::nullopt;
  }
  size_t sent = 0;
  while (sent < rib.size()) {
    ssize_t n = send(fd, rib.data() + sent, rib.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += size_t(n);
  }
  // End of the RIB; the answer comes back on the same connection.
  shutdown(fd, SHUT_WR);
  std::string answer;
  char buffer[4096];
  ssize_t n;
  while ((n = read(fd, buffer, sizeof buffer)) > 0) answer.append(buffer, size_t(n));
  close(fd);
  while (!answer.empty() && answer.back() == '\n') answer.pop_back();
  if (sent < rib.size()) {
    error = host + ":" + std::to_string(port) + ": the connection closed after " + std::to_string(sent) + " bytes";
    return std::nullopt;
  }
  return answer;
}

}  // namespace ribfarm::farmclient
