#pragma once
// The coordinator's CURVE authentication: a ZAP handler (ZeroMQ RFC 27) on
// inproc://zeromq.zap.01 in the coordinator's context, answering each CURVE handshake with
// "200" for a public key listed in the authorised keys and "400" for any other, which is
// refused and logged with its key and the peer's address. The authorised keys are public
// key files (*.pub) in a directory, or files of keys one a line; they are read again when a
// file or directory changes, so a worker's key is added without a restart. A peer that does
// not speak CURVE at all (a plain client) never reaches ZAP: the router's monitor reports
// its failed handshake, which is logged too, with the address (TCP) or process (ipc) of the
// peer read from the connection's socket when it was accepted.
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>
#include <zmq.hpp>

namespace ribfarm::server {

class CurveAuth {
 public:
  using Log = std::function<void(const std::string&)>;
  // Binds the handler in `context` and watches `router`'s handshakes (before `router`
  // binds). Throws std::runtime_error when a path in `authorized` cannot be read.
  CurveAuth(zmq::context_t& context, zmq::socket_t& router, std::vector<std::string> authorized, Log log);
  ~CurveAuth();
  CurveAuth(const CurveAuth&) = delete;
  CurveAuth& operator=(const CurveAuth&) = delete;

  // Handshakes answered so far.
  uint64_t accepted() const { return accepted_; }
  uint64_t refused() const { return refused_; }

 private:
  // The handler's thread, the only one touching what follows after construction.
  void serve();
  void answerZap();
  void readMonitor();
  bool authorized(const std::string& z85Key);
  // Reads the keys again when a path's modification time changed (looked at once a second
  // at most, so a thousand workers connecting at once cost a few directory scans); `error`
  // names the files that could not be read, whose keys are then refused.
  void reload(std::string& error);
  // Logs a refusal; the same one again within 10 s is only counted, so a peer retrying in a
  // loop cannot flood the log (nor, with ever new keys, the memory that remembers them).
  void refusal(const std::string& what);

  zmq::socket_t socket_;
  zmq::socket_t monitor_;
  std::vector<std::string> paths_;
  Log log_;
  std::set<std::string> keys_;
  std::map<std::string, long long> stamps_;  // path -> modification time seen
  std::chrono::steady_clock::time_point checked_{};  // when stamps_ were last compared
  struct Logged {
    std::chrono::steady_clock::time_point at;
    uint64_t since = 0;  // repeats not logged
  };
  std::map<std::string, Logged> refusals_;
  std::map<int, std::string> peers_;  // open connections: descriptor -> peer address
  bool handshakeFailed_ = false;      // the next disconnection is a refused handshake's
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> accepted_{0}, refused_{0};
  std::thread thread_;
};

}  // namespace ribfarm::server

namespace ribfarm::server {

struct CurveServerSettings {
  std::string secretKeyFile;                // empty: no CURVE
  std::vector<std::string> authorizedKeys;  // public key files or directories of *.pub
  bool allowPlain = false;                  // plain on an endpoint other hosts reach
};

// Makes `router` (not yet bound) a CURVE server with a ZAP handler when a secret key is
// given; returns the handler, or null for a plain socket. Throws std::runtime_error for an
// endpoint other hosts can reach without CURVE (unless allowPlain) and for unusable keys.
std::unique_ptr<CurveAuth> secureRouter(zmq::context_t& context, zmq::socket_t& router, const std::string& endpoint,
                                        const CurveServerSettings& settings, CurveAuth::Log log);

}  // namespace ribfarm::server
