#pragma once
// The coordinator's plain TCP port for raw RIB: what a modeler or `cat scene.rib | nc HOST
// PORT` sends. Each connection is one job; its bytes are read to the end of the stream on a
// thread of this listener and handed to the coordinator's loop, which answers on the same
// connection ("job N submitted" or the error) and closes it. Who may connect, how many at
// once and how long one may stay silent are RibPortAccess's; refusals are logged.
#include <atomic>
#include <functional>
#include <deque>
#include <list>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "RibPortAccess.h"

namespace ribfarm::server {

struct RawRibStream {
  int fd = -1;       // the connection, for the answer; the taker closes it
  std::string peer;  // "HOST:PORT"
  std::string rib;
  std::string error;  // set when the stream was cut short (too large, read error)
};

class RawRibListener {
 public:
  using Log = std::function<void(const std::string&)>;
  // Binds `host`:`port` (0: a port the system picks). Throws std::runtime_error.
  RawRibListener(const std::string& host, int port, size_t maxBytes, RibPortAccess access = {}, Log log = {});
  ~RawRibListener();
  RawRibListener(const RawRibListener&) = delete;
  RawRibListener& operator=(const RawRibListener&) = delete;

  int port() const { return port_; }
  // The streams read to their end since the last call.
  std::vector<RawRibStream> take();
  // Answers a stream with one line and closes it.
  static void answer(RawRibStream& stream, const std::string& line);

 private:
  void acceptLoop();
  void readLoop(int fd, std::string peer, bool needsToken, std::atomic<bool>& done);
  // Answers and closes a connection refused before it is read, and logs why.
  void refuse(int fd, const std::string& peer, const std::string& why);

  int listenFd_ = -1;
  int port_ = 0;
  size_t maxBytes_;
  RibPortAccess access_;
  Log log_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::deque<RawRibStream> ready_;
  struct Reader {
    std::thread thread;
    std::atomic<bool> done{false};
  };
  std::list<Reader> readers_;  // joined once done, by the accepting thread
  std::thread acceptor_;
};

}  // namespace ribfarm::server
