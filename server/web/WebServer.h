#pragma once
// The coordinator's web monitor: the page (static/, built into the program) and the JSON API
// under /api/v1/ (docs/api.md) on cpp-httplib, over HTTPS when given a certificate. It reaches
// the coordinator's loop only through CoordinatorLink (the protocol on the loop's in-process
// endpoint) and follows it with EventSampler, whose events /api/v1/events streams.
#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "server/web/CoordinatorLink.h"
#include "server/web/EventHub.h"
#include "server/web/EventSampler.h"
#include "server/web/Thumbnails.h"
#include "server/web/WebAuth.h"
#include "server/web/WebSettings.h"

namespace httplib {
class Server;
}

namespace ribfarm::web {

class WebServer {
 public:
  // The most event streams open at once (each holds one of kThreads threads), and the largest
  // request body (an action's JSON is a few bytes).
  static constexpr int kThreads = 24;
  static constexpr int kMaxStreams = 16;
  static constexpr size_t kMaxBody = 4096;

  // Serves on settings.host:port (0: a port the system picks), reaching the coordinator at
  // `endpoint` in `context` as a peer whose routing id starts with `peers`. Throws
  // std::runtime_error when the settings cannot serve (webToken) or the port cannot be bound.
  WebServer(const WebSettings& settings, zmq::context_t& context, const std::string& endpoint, const std::string& peers);
  ~WebServer();

  int port() const { return port_; }
  bool tls() const { return tls_; }

 private:
  void routes();

  WebAuth auth_;
  CoordinatorLink link_;
  EventHub hub_;
  EventSampler sampler_;
  Thumbnails thumbnails_;
  std::unique_ptr<httplib::Server> http_;
  std::atomic<int> streams_{0};
  int port_ = 0;
  bool tls_ = false;
  std::thread thread_;
};

}  // namespace ribfarm::web
