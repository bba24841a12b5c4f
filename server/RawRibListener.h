#pragma once
// The coordinator's plain TCP port for raw RIB: what a modeler or `cat scene.rib | nc HOST
// PORT` sends. Each connection is one job; its bytes are read on a thread of this listener
// and handed to the coordinator's loop as they arrive (so frames render while the rest of the
// stream is still coming); at the end of the stream the loop answers on the same connection
// ("job N submitted" or the error) and closes it. Who may connect, how many at once and how
// long one may stay silent are RibPortAccess's; refusals are logged.
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <list>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/RibPortAccess.h"

namespace ribfarm::server {

// A piece of one connection's stream, in arrival order.
struct RawRibStream {
  uint64_t id = 0;   // the connection, unique in the listener's life
  int fd = -1;       // the connection, for the answer; the taker of the last piece closes it
  std::string peer;  // "HOST:PORT"
  std::string rib;   // the bytes of this piece
  bool ended = false;  // the last piece: the stream ended (or was cut short)
  std::string error;   // set when the stream was cut short (too large, read error)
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
  // The pieces read since the last call.
  std::vector<RawRibStream> take();
  bool pending() const { return pending_.load(); }
  // Answers a stream with one line and closes it.
  static void answer(RawRibStream& stream, const std::string& line);

 private:
  void acceptLoop();
  void readLoop(uint64_t id, int fd, std::string peer, bool needsToken, std::atomic<bool>& done);
  void hand(RawRibStream piece);
  // Answers and closes a connection refused before it is read, and logs why.
  void refuse(int fd, const std::string& peer, const std::string& why);

  int listenFd_ = -1;
  int port_ = 0;
  size_t maxBytes_;
  RibPortAccess access_;
  Log log_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> pending_{false};
  uint64_t nextId_ = 1;
  std::mutex mutex_;
  std::deque<RawRibStream> ready_;
  struct Reader {
    std::thread thread;
    std::atomic<bool> done{false};
    uint32_t address = 0;  // the peer's, host byte order
  };
  std::list<Reader> readers_;  // joined once done, by the accepting thread
  std::thread acceptor_;
};

}  // namespace ribfarm::server
