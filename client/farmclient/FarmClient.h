#pragma once
// A client's side of the coordinator's requests: submit a job, ask for jobs and workers,
// cancel, pause and resume. Each call is one request and one reply; nullopt when the
// coordinator does not answer within the timeout, or sooner when the connection shows why
// it cannot (failure() says which: nothing listening, keys refused, CURVE required).
// Given several coordinators ("A,B": one leads, the others stand by), a call goes to the one
// that last answered as the leader first, then to the leader a standby names, then to the
// others; a submission that went out unanswered is not sent again (it may have been taken).
#include <chrono>
#include <optional>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "proto/CurveKeys.h"
#include "proto/Wire.h"
#include "proto/ribfarm.pb.h"

namespace ribfarm::farmclient {

class FarmClient {
 public:
  // `endpoint`: one endpoint, or several separated by commas.
  explicit FarmClient(std::string endpoint, std::chrono::milliseconds timeout = std::chrono::seconds(10));

  std::optional<ribfarm::v1::Reply> submit(const ribfarm::v1::JobSubmit& job);
  std::optional<ribfarm::v1::JobList> jobs(uint64_t job = 0);  // 0: every job
  std::optional<ribfarm::v1::WorkerList> workers();
  std::optional<ribfarm::v1::Reply> control(uint64_t job, ribfarm::v1::JobControl::Action action);
  // The list of a job's files (empty name), or `maxBytes` (0: the coordinator's chunk) of one from `offset`.
  std::optional<ribfarm::v1::FetchReply> fetch(uint64_t job, const std::string& name = {}, uint64_t offset = 0,
                                               uint64_t maxBytes = 0);
  const std::string& endpoint() const { return endpoint_; }
  // Talks CURVE from now on (the coordinator's public key and this client's pair).
  void useCurve(proto::CurveClientKeys keys) { curve_ = std::move(keys); }
  // Why the last call got no reply.
  const proto::ConnectFailure& failure() const { return failure_; }

 private:
  // `resend`: whether an unanswered request may go to the next coordinator.
  std::optional<ribfarm::v1::Envelope> call(ribfarm::v1::Envelope request, bool resend = true);

  std::string endpoint_;
  std::vector<std::string> endpoints_;
  std::string leader_;  // the one that answered last
  std::chrono::milliseconds timeout_;
  std::optional<proto::CurveClientKeys> curve_;
  proto::ConnectFailure failure_;
  zmq::context_t context_;
};

// The job a RIB file makes: its bytes and every file of its tree it refers to (archives,
// shaders, textures found next to it or on its search paths). "-" reads standard input,
// which brings no files.
struct JobSource {
  std::string rib;
  std::string sourceName;
  std::vector<std::pair<std::string, std::string>> files;  // path in the job, contents
  std::string error;  // set when the RIB cannot be read
};
JobSource readJobSource(const std::string& path);

// Sends raw RIB to a coordinator's RIB port and returns its one-line answer ("job N
// submitted", or "job N failed: ..."); nullopt, with `error` set, when the port cannot be
// reached.
std::optional<std::string> streamRib(const std::string& host, int port, const std::string& rib, std::string& error);

}  // namespace ribfarm::farmclient
