#include "server/RawRibListener.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace ribfarm::server {

namespace {

// Streams one address may have open at once, so one host cannot hold every slot.
constexpr int kMaxStreamsPerAddress = 4;
// How long a peer that needs the token has to send its line: a peer that does not know it
// must not hold a slot for the idle cut-off.
constexpr auto kTokenDeadline = std::chrono::seconds(5);
// From when a stream is let in, how long before its average rate must reach the minimum.
constexpr auto kRateGrace = std::chrono::seconds(10);

// A ZeroMQ peer (ZMTP 2 and 3, RFC 23) opens with a signature: 0xFF, eight bytes, 0x7F. No
// RIB starts with 0xFF (not ASCII, and not a binary RIB token). Yes when `head` is one;
// nullopt while too few bytes have come to tell.
std::optional<bool> zmtpSignature(const std::string& head) {
  if (head.empty() || static_cast<unsigned char>(head[0]) != 0xFF) return false;
  if (head.size() < 10) return std::nullopt;
  return head[9] == 0x7F;
}

}  // namespace

RawRibListener::RawRibListener(const std::string& host, int port, size_t maxBytes, RibPortAccess access, Log log)
    : maxBytes_(maxBytes), access_(std::move(access)), log_(std::move(log)) {
  listenFd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listenFd_ < 0) throw std::runtime_error(std::string("RIB port: socket: ") + std::strerror(errno));
  int one = 1;
  setsockopt(listenFd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(uint16_t(port));
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1) {
    close(listenFd_);
    throw std::runtime_error("RIB port: \"" + host + "\" is not an IPv4 address");
  }
  if (bind(listenFd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(listenFd_, 16) != 0) {
    std::string why = std::strerror(errno);
    close(listenFd_);
    throw std::runtime_error("RIB port " + host + ":" + std::to_string(port) + ": " + why);
  }
  socklen_t length = sizeof address;
  getsockname(listenFd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  acceptor_ = std::thread([this] { acceptLoop(); });
}

RawRibListener::~RawRibListener() {
  stop_ = true;
  acceptor_.join();
  for (Reader& r : readers_) r.thread.join();
  close(listenFd_);
  for (RawRibStream& s : ready_)
    if (s.ended) close(s.fd);
}

void RawRibListener::acceptLoop() {
  while (!stop_) {
    pollfd p{listenFd_, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    sockaddr_in from{};
    socklen_t length = sizeof from;
    int fd = accept4(listenFd_, reinterpret_cast<sockaddr*>(&from), &length, SOCK_CLOEXEC);
    if (fd < 0) continue;
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &from.sin_addr, text, sizeof text);
    std::string peer = std::string(text) + ":" + std::to_string(ntohs(from.sin_port));
    for (auto it = readers_.begin(); it != readers_.end();) {
      if (!it->done) {
        ++it;
        continue;
      }
      it->thread.join();
      it = readers_.erase(it);
    }
    if (int(readers_.size()) >= access_.maxConnections) {
      refuse(fd, peer, "too many RIB streams at once (limit " + std::to_string(access_.maxConnections) + ")");
      continue;
    }
    const uint32_t address = ntohl(from.sin_addr.s_addr);
    if (std::count_if(readers_.begin(), readers_.end(), [&](const Reader& r) { return r.address == address; }) >=
        kMaxStreamsPerAddress) {
      refuse(fd, peer, "too many RIB streams from " + std::string(text) + " at once (limit " +
                           std::to_string(kMaxStreamsPerAddress) + ")");
      continue;
    }
    const bool allowed = access_.allows(ntohl(from.sin_addr.s_addr));
    if (!allowed && access_.token.empty()) {
      refuse(fd, peer, std::string(text) + " is not in a network allowed to send RIB (--rib-allow)");
      continue;
    }
    Reader& reader = readers_.emplace_back();
    reader.address = address;
    reader.thread = std::thread(
        [this, id = nextId_++, fd, peer, allowed, &reader] { readLoop(id, fd, peer, !allowed, reader.done); });
  }
}

void RawRibListener::refuse(int fd, const std::string& peer, const std::string& why) {
  if (log_) log_("RIB port: refused " + peer + ": " + why);
  RawRibStream stream{0, fd, peer, {}, true, {}};
  answer(stream, "error: refused: " + why);
}

void RawRibListener::readLoop(uint64_t id, int fd, std::string peer, bool needsToken, std::atomic<bool>& done) {
  RawRibStream last{id, fd, std::move(peer), {}, true, {}};
  size_t total = 0;
  char buffer[1 << 16];
  const auto accepted = std::chrono::steady_clock::now();
  auto lastData = accepted;
  // A peer outside the allowed networks must open with the token line; its bytes wait here
  // until that line is complete.
  std::string head;
  const size_t tokenLineMax = std::string(kRibTokenPrefix).size() + access_.token.size() + 2;
  auto admitted = accepted;  // let in: its network, else its token line
  size_t admittedBytes = 0;   // read since
  // The stream's first bytes wait until they show whether a ZeroMQ client sent them.
  std::string first;
  bool started = false;
  while (!stop_) {
    const auto now = std::chrono::steady_clock::now();
    if (!needsToken && access_.minBytesPerSecond > 0 && now - admitted >= kRateGrace) {
      const double seconds = std::chrono::duration<double>(now - admitted).count();
      if (double(admittedBytes) < seconds * access_.minBytesPerSecond) {
        last.error = "sent " + std::to_string(admittedBytes) + " bytes in " + std::to_string(int(seconds)) +
                     " s, under the minimum of " + std::to_string(access_.minBytesPerSecond) +
                     " bytes a second (--rib-min-rate); the stream is cut off";
        break;
      }
    }
    if (needsToken && now - accepted > kTokenDeadline) {
      last.error = "refused: no ##ribfarm-token line within " + std::to_string(kTokenDeadline.count()) + " s";
      break;
    }
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) {
      if (std::chrono::steady_clock::now() - lastData > std::chrono::seconds(access_.idleSeconds)) {
        last.error = "no data for " + std::to_string(access_.idleSeconds) + " s; the stream is cut off";
        break;
      }
      continue;
    }
    ssize_t n = read(fd, buffer, sizeof buffer);
    lastData = std::chrono::steady_clock::now();
    if (n == 0) {
      // A stream that ends before its token line is a refusal, so it leaves no job behind.
      if (needsToken) last.error = "refused: the stream does not start with a valid ##ribfarm-token line";
      if (!started && !first.empty()) hand({id, fd, last.peer, std::move(first), false, {}});
      break;
    }
    if (n < 0) {
      if (errno == EINTR) continue;
      last.error = std::string("read: ") + std::strerror(errno);
      break;
    }
    total += size_t(n);
    if (!needsToken) admittedBytes += size_t(n);
    if (total > maxBytes_) {
      last.error = "limit --max-rib-bytes: the stream is over the limit of " + std::to_string(maxBytes_) + " bytes";
      break;
    }
    std::string piece(buffer, size_t(n));
    if (needsToken) {
      head += piece;
      const size_t end = head.find('\n');
      if (end == std::string::npos && head.size() < tokenLineMax) continue;
      std::string line = head.substr(0, end);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (end == std::string::npos || !access_.tokenMatches(line)) {
        last.error = "refused: the stream does not start with a valid ##ribfarm-token line";
        break;
      }
      piece = head.substr(end + 1);
      needsToken = false;
      admitted = std::chrono::steady_clock::now();
      admittedBytes = piece.size();
    }
    if (!started && !piece.empty()) {
      // A ZeroMQ client pointed at this port (the coordinator's --listen endpoint is
      // another): refused before anything becomes a job. It waits for a greeting and never
      // reads the answer, but a person with nc does.
      first += piece;
      const std::optional<bool> zmq = zmtpSignature(first);
      if (!zmq) continue;
      if (*zmq) {
        last.error = "refused: a ZeroMQ client (its ZMTP greeting): this is the raw RIB port; ribfarm and workers "
                     "connect to the coordinator's --listen endpoint";
        break;
      }
      started = true;
      piece = std::move(first);
    }
    if (!piece.empty()) hand({id, fd, last.peer, std::move(piece), false, {}});
  }
  if (stop_) close(fd);
  else hand(std::move(last));
  done = true;
}

void RawRibListener::hand(RawRibStream piece) {
  std::lock_guard lock(mutex_);
  // Consecutive pieces of one stream travel as one.
  if (!ready_.empty() && ready_.back().id == piece.id && !ready_.back().ended && !piece.ended) ready_.back().rib += piece.rib;
  else ready_.push_back(std::move(piece));
  pending_ = true;
}

std::vector<RawRibStream> RawRibListener::take() {
  std::lock_guard lock(mutex_);
  std::vector<RawRibStream> out(std::make_move_iterator(ready_.begin()), std::make_move_iterator(ready_.end()));
  ready_.clear();
  pending_ = false;
  return out;
}

void RawRibListener::answer(RawRibStream& stream, const std::string& line) {
  std::string text = line + "\n";
  size_t sent = 0;
  while (sent < text.size()) {
    ssize_t n = send(stream.fd, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += size_t(n);
  }
  close(stream.fd);
  stream.fd = -1;
}

}  // namespace ribfarm::server
