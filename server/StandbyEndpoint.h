#pragma once
// A standby coordinator's endpoint: bound where the leader's would be (with the same CURVE
// settings), it answers every request with NotLeader naming the leader's endpoint, so a
// worker or client given several coordinators goes on to the leader. It reads no state and
// keeps no peer: a worker's hello, a result or a submission is answered the same way.
#include <chrono>
#include <memory>
#include <string>
#include <zmq.hpp>

#include "server/CurveAuth.h"

namespace ribfarm::server {

class StandbyEndpoint {
 public:
  // Binds `endpoint`; throws std::runtime_error as the coordinator's endpoint does.
  StandbyEndpoint(const std::string& endpoint, const CurveServerSettings& curve, CurveAuth::Log log);
  ~StandbyEndpoint();  // unbound and closed when it returns: the leader's endpoint may bind there
  StandbyEndpoint(const StandbyEndpoint&) = delete;
  StandbyEndpoint& operator=(const StandbyEndpoint&) = delete;

  // Answers what arrives within `wait`; `leader` is the leader's endpoint ("" when none leads).
  void serve(const std::string& leader, std::chrono::milliseconds wait);
  uint64_t answered() const { return answered_; }

 private:
  zmq::context_t context_;
  std::unique_ptr<CurveAuth> auth_;  // closed before context_
  zmq::socket_t router_;
  uint64_t answered_ = 0;
};

}  // namespace ribfarm::server
