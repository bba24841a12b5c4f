#pragma once
// The web monitor's way to the coordinator's loop: a DEALER on the loop's in-process endpoint
// (Coordinator::kInprocEndpoint), speaking the protocol as the `ribfarm` client does. The
// HTTP threads never touch the loop's state; they ask, one request at a time (the loop
// answers one at a time anyway), and wait for the answer.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <zmq.hpp>

#include "proto/ribfarm.pb.h"

namespace ribfarm::web {

class CoordinatorLink {
 public:
  // `peers`: the prefix the coordinator serves in-process routing ids by (Coordinator::inprocPeers).
  CoordinatorLink(zmq::context_t& context, std::string endpoint, std::string peers);
  ~CoordinatorLink();

  // The coordinator's answer to `request`, or nullopt when none came within `timeout`; the
  // socket is then made anew, so a late answer cannot be taken for the next one's.
  std::optional<ribfarm::v1::Envelope> ask(ribfarm::v1::Envelope request,
                                           std::chrono::milliseconds timeout = std::chrono::seconds(10));
  // Every ask from now on (and the one waiting) ends unanswered: the server is stopping and
  // the loop may already have.
  void close() { closing_ = true; }

 private:
  void connect();

  zmq::context_t& context_;
  std::string endpoint_;
  std::string peers_;
  uint64_t connections_ = 0;  // each socket's routing id is its own: the ROUTER may not yet have dropped the last
  std::atomic<bool> closing_{false};
  std::mutex mutex_;
  zmq::socket_t socket_;
};

}  // namespace ribfarm::web
