#include "proto/Wire.h"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace ribfarm::proto {

bool sendEnvelope(zmq::socket_t& socket, ribfarm::v1::Envelope e, const std::string& peer) {
  e.set_version(kProtocolVersion);
  std::string bytes = e.SerializeAsString();
  try {
    if (!peer.empty() && !socket.send(zmq::buffer(peer), zmq::send_flags::sndmore | zmq::send_flags::dontwait))
      return false;
    return socket.send(zmq::buffer(bytes), zmq::send_flags::dontwait).has_value();
  } catch (const zmq::error_t&) {
    return false;
  }
}

namespace {

// A ROUTER's peer may name its own routing id, and one that equals an id libzmq later gives
// another peer aborts the process in libzmq (a duplicate is an assertion there). Our peers
// never name one, and a peer that does is not served: libzmq's own ids are 5 bytes, a zero
// byte first, and the handshake's metadata says what the peer named ("Identity"). The API
// gives that as C text, so a name of libzmq's own form (a zero byte first) cannot be told
// from none; the coordinator seeds those ids (Coordinator.cpp) and never shows them. A
// message without metadata skipped the ZMTP 3 handshake and is not served either.
bool choseRoutingId(const std::string& peer, zmq::message_t& part) {
  const char* chosen = zmq_msg_gets(part.handle(), "Identity");
  return !chosen || *chosen || peer.size() != 5 || peer[0] != '\0';
}

}  // namespace

std::optional<Incoming> receiveEnvelope(zmq::socket_t& socket, bool router, std::string* dropped,
                                        const AdmitMessage& admit, std::string_view inprocPeers) {
  Incoming in;
  zmq::message_t part;
  if (!socket.recv(part, zmq::recv_flags::dontwait)) return std::nullopt;
  if (router) {
    in.peer = part.to_string();
    if (!part.more()) return std::nullopt;
    if (!socket.recv(part, zmq::recv_flags::dontwait)) return std::nullopt;
  }
  // Anything past the envelope is not ours; drain it.
  bool extra = part.more();
  while (extra) {
    zmq::message_t rest;
    if (!socket.recv(rest, zmq::recv_flags::dontwait)) break;
    extra = rest.more();
  }
  const bool inproc = !inprocPeers.empty() && std::string_view(in.peer).substr(0, inprocPeers.size()) == inprocPeers;
  if (router && !inproc && choseRoutingId(in.peer, part)) {
    if (dropped) *dropped = "the peer chose its own routing id (ZMQ_ROUTING_ID), which ribfarm peers never do";
    return std::nullopt;
  }
  if (admit) {
    std::string why = admit(in.peer, std::string_view(static_cast<const char*>(part.data()), part.size()));
    if (!why.empty()) {
      if (dropped) *dropped = std::move(why);
      return std::nullopt;
    }
  }
  if (!in.envelope.ParseFromArray(part.data(), int(part.size()))) {
    if (dropped) *dropped = "message does not parse as a ribfarm envelope";
    return std::nullopt;
  }
  if (in.envelope.version() != kProtocolVersion) {
    if (dropped) *dropped = "protocol version " + std::to_string(in.envelope.version()) + ", expected " +
                            std::to_string(kProtocolVersion);
    return std::nullopt;
  }
  return in;
}

std::string utf8Text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b = byte(i);
    size_t length = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    bool valid = length != 0 && i + length <= text.size();
    for (size_t k = 1; valid && k < length; ++k) valid = (byte(i + k) & 0xC0) == 0x80;
    if (valid && length > 1) {
      // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either.
      uint32_t cp = b & (0x7F >> length);
      for (size_t k = 1; k < length; ++k) cp = (cp << 6) | (byte(i + k) & 0x3F);
      static constexpr uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
      valid = cp >= kSmallest[length] && cp <= 0x10FFFF && (cp < 0xD800 || cp > 0xDFFF);
    }
    if (valid) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", b);
      out += escaped;
      ++i;
    }
  }
  return out;
}

std::string peerText(std::string_view text, size_t maxBytes) {
  std::string out;
  for (unsigned char c : text.substr(0, maxBytes)) {
    if (c >= 0x20 && c != 0x7F) {
      out.push_back(char(c));
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
      out += escaped;
    }
  }
  out = utf8Text(out);
  return text.size() > maxBytes ? out + "..." : out;
}

bool pollFor(zmq::pollitem_t* items, size_t count, std::chrono::milliseconds timeout) {
  try {
    zmq::poll(items, count, timeout);
    return true;
  } catch (const zmq::error_t& e) {
    if (e.num() == EINTR) return false;
    throw;
  }
}

namespace {

// How long a TCP connect may take before the endpoint counts as nothing listening, and how
// long the plain connect that confirms it may take on top.
constexpr std::chrono::milliseconds kConnectTimeout{1500};
constexpr std::chrono::milliseconds kProbeTimeout{500};
// How long a request goes on trying an endpoint where nothing listens.
constexpr std::chrono::milliseconds kNothingListeningGrace{1500};

// "HOST:PORT" of a tcp:// endpoint, the path of an ipc:// one; the endpoint itself otherwise.
std::string addressOf(const std::string& endpoint) {
  for (const char* scheme : {"tcp://", "ipc://"})
    if (endpoint.rfind(scheme, 0) == 0) return endpoint.substr(std::strlen(scheme));
  return endpoint;
}

// A plain connect to `endpoint` (tcp:// or ipc://), as a user would try with nc: the
// connected socket, or -1 with `why` the system's reason (empty for another kind of endpoint).
int connectPlain(const std::string& endpoint, std::string& why) {
  const auto finish = [&](int fd, int rc) -> int {
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      int ready = poll(&p, 1, int(kProbeTimeout.count()));
      int error = 0;
      socklen_t size = sizeof error;
      if (ready <= 0) error = ETIMEDOUT;
      else getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size);
      rc = error ? -1 : 0;
      errno = error;
    }
    if (rc == 0) return fd;
    why = std::strerror(errno);
    close(fd);
    return -1;
  };
  why.clear();
  if (endpoint.rfind("ipc://", 0) == 0) {
    const std::string path = endpoint.substr(6);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    if (path.empty() || path.size() >= sizeof address.sun_path) return -1;
    std::memcpy(address.sun_path, path.data(), path.size());
    if (path[0] == '@') address.sun_path[0] = '\0';  // abstract, as libzmq writes it
    int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) return -1;
    return finish(fd, connect(fd, reinterpret_cast<sockaddr*>(&address),
                              socklen_t(offsetof(sockaddr_un, sun_path) + path.size() + (path[0] == '@' ? 0 : 1))));
  }
  if (endpoint.rfind("tcp://", 0) != 0) return -1;
  const std::string address = endpoint.substr(6);
  const size_t colon = address.rfind(':');
  if (colon == std::string::npos) return -1;
  std::string host = address.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  // A "source;host" endpoint (libzmq's form for a local address) connects to the host.
  if (size_t semi = host.find(';'); semi != std::string::npos) host = host.substr(semi + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (int rc = getaddrinfo(host.c_str(), address.substr(colon + 1).c_str(), &hints, &found); rc != 0) {
    why = gai_strerror(rc);
    return -1;
  }
  int fd = -1;
  why = "no address";
  for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    int s = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
    if (s >= 0) fd = finish(s, connect(s, a->ai_addr, a->ai_addrlen));
  }
  freeaddrinfo(found);
  if (fd >= 0) why.clear();
  return fd;
}

// Empty when a plain connect to `endpoint` works (or cannot be tried), else why not.
std::string plainConnectFails(const std::string& endpoint) {
  std::string why;
  int fd = connectPlain(endpoint, why);
  if (fd >= 0) close(fd);
  return why;
}

// The security mechanism ("NULL", "CURVE") the ZeroMQ peer at `endpoint` greets with (ZMTP
// 3, RFC 23): its greeting is read after our signature and major version alone, so it tells
// its mechanism before it sees ours (and before it can close on a mismatch). Empty when what
// answers is not ZeroMQ, or nothing does.
std::string greetingMechanism(const std::string& endpoint) {
  std::string why;
  int fd = connectPlain(endpoint, why);
  if (fd < 0) return {};
  const unsigned char hello[11] = {0xFF, 0, 0, 0, 0, 0, 0, 0, 1, 0x7F, 3};
  std::string greeting;
  if (send(fd, hello, sizeof hello, MSG_NOSIGNAL) == ssize_t(sizeof hello)) {
    const auto deadline = std::chrono::steady_clock::now() + kProbeTimeout;
    while (greeting.size() < 32) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      pollfd p{fd, POLLIN, 0};
      if (left.count() <= 0 || poll(&p, 1, int(left.count())) <= 0) break;
      char buffer[64];
      ssize_t n = recv(fd, buffer, sizeof buffer, 0);
      if (n <= 0) break;
      greeting.append(buffer, size_t(n));
    }
  }
  close(fd);
  if (greeting.size() < 32 || static_cast<unsigned char>(greeting[0]) != 0xFF || greeting[9] != 0x7F) return {};
  std::string mechanism = greeting.substr(12, 20);
  mechanism.erase(mechanism.find_last_not_of('\0') + 1);
  return mechanism;
}

std::atomic<uint64_t> nextWatch{1};

}  // namespace

ConnectionWatch::ConnectionWatch(zmq::context_t& context, zmq::socket_t& socket, std::string endpoint,
                                 const CurveClientKeys* curve, std::string peer)
    : socket_(socket.handle()),
      monitor_(context, zmq::socket_type::pair),
      endpoint_(std::move(endpoint)),
      curve_(curve != nullptr),
      publicKey_(curve ? curve->own.publicKey : std::string()),
      peer_(std::move(peer)) {
  const std::string address = "inproc://ribfarm-connection-" + std::to_string(nextWatch++);
  if (zmq_socket_monitor(socket.handle(), address.c_str(),
                         ZMQ_EVENT_CONNECT_RETRIED | ZMQ_EVENT_HANDSHAKE_SUCCEEDED | ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL |
                             ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL | ZMQ_EVENT_HANDSHAKE_FAILED_AUTH) != 0)
    throw zmq::error_t();
  monitor_.set(zmq::sockopt::linger, 0);
  // No limit on unread events: a full pipe blocks the I/O thread's send as no reader does.
  monitor_.set(zmq::sockopt::rcvhwm, 0);
  monitor_.connect(address);
  // A connect to a host that drops it ends here, not after the system's minutes.
  socket.set(zmq::sockopt::connect_timeout, int(kConnectTimeout.count()));
}

ConnectionWatch::~ConnectionWatch() { zmq_socket_monitor(socket_, nullptr, 0); }

std::optional<ConnectFailure> ConnectionWatch::read(bool* handshook) {
  const std::string at = "the coordinator at " + endpoint_;
  while (true) {
    // An event: 16-bit event and 32-bit value, then the connection's address.
    zmq::message_t event, address;
    if (!monitor_.recv(event, zmq::recv_flags::dontwait)) return std::nullopt;
    if (event.more()) (void)monitor_.recv(address, zmq::recv_flags::dontwait);
    if (event.size() < 6) continue;
    uint16_t id;
    uint32_t value;
    std::memcpy(&id, event.data(), 2);
    std::memcpy(&value, static_cast<const char*>(event.data()) + 2, 4);
    ConnectFailure f;
    const auto mismatch = [&] {  // the two sides' mechanisms differ
      if (curve_) return ConnectFailure{ConnectFailure::kCurveUnexpected,
                                        at + " does not talk CURVE: leave out --coordinator-key and --key"};
      return ConnectFailure{ConnectFailure::kCurveRequired,
                            at + " requires CURVE: give --coordinator-key (its public key, coordinator.pub) and --key (this " +
                                peer_ + "'s secret key, whose public key the coordinator admits)"};
    };
    switch (id) {
      case ZMQ_EVENT_HANDSHAKE_SUCCEEDED:
        if (handshook) *handshook = true;
        continue;
      case ZMQ_EVENT_CONNECT_RETRIED: {
        // libzmq's connect failed (or took too long): a plain connect says why, or that it
        // works by now (the coordinator just started).
        const std::string why = plainConnectFails(endpoint_);
        if (why.empty()) continue;
        f.kind = ConnectFailure::kNothingListening;
        f.message = "nothing listens at " + addressOf(endpoint_) + " (" + why +
                    "): is the coordinator running, and is that its --listen endpoint?";
        return f;
      }
      case ZMQ_EVENT_HANDSHAKE_FAILED_AUTH:
        f.kind = ConnectFailure::kKeysRefused;
        f.message = at + " refused this " + peer_ + "'s CURVE key (status " + std::to_string(value) + "): its public key " +
                    publicKey_ + " must be among the coordinator's --authorized-keys";
        return f;
      case ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL:
        if (value == ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH) {
          f = mismatch();
        } else if (curve_ && value >= ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC && value < 0x20000000) {
          f.kind = ConnectFailure::kKeysRefused;
          f.message = at + ": the CURVE handshake failed (protocol error " + std::to_string(value) +
                      "): is --coordinator-key the coordinator's public key?";
        } else {
          char code[16];
          std::snprintf(code, sizeof code, "0x%08X", value);
          f.kind = ConnectFailure::kNotZeroMq;
          f.message = "the ZeroMQ handshake with " + addressOf(endpoint_) + " failed (protocol error " + code +
                      "): is that the coordinator's --listen endpoint (not its --rib-port)?";
        }
        return f;
      case ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL: {
        // The peer closed the connection during the handshake: a CURVE server does so when
        // a client's box does not open with its key, and on a client without keys, often
        // before its own greeting (which names its mechanism) gets out. Its greeting, asked
        // for alone, tells which.
        if (!mechanism_) mechanism_ = greetingMechanism(endpoint_);  // once: libzmq retries many times a second
        const std::string& mechanism = *mechanism_;
        if (!mechanism.empty() && (mechanism == "CURVE") != curve_) {
          f = mismatch();
        } else if (mechanism == "CURVE") {
          f.kind = ConnectFailure::kKeysRefused;
          f.message = at + " ended the CURVE handshake: is --coordinator-key its public key (coordinator.pub)?";
        } else {
          f.kind = ConnectFailure::kNotZeroMq;
          f.message = addressOf(endpoint_) +
                      " closed the connection during the ZeroMQ handshake: is that the coordinator's --listen "
                      "endpoint (not its --rib-port)?";
        }
        return f;
      }
      default: continue;
    }
  }
}

std::optional<ribfarm::v1::Envelope> callCoordinator(zmq::context_t& context, const std::string& endpoint,
                                                     ribfarm::v1::Envelope request,
                                                     std::chrono::milliseconds timeout,
                                                     const CurveClientKeys* curve, ConnectFailure* failure) {
  zmq::socket_t socket(context, zmq::socket_type::dealer);
  socket.set(zmq::sockopt::linger, 0);
  if (curve) applyCurveClient(socket, *curve);
  ConnectionWatch watch(context, socket, endpoint, curve, "client");
  socket.connect(endpoint);
  request.set_version(kProtocolVersion);
  std::string bytes = request.SerializeAsString();
  const auto noAnswer = [&] {
    if (failure) *failure = {ConnectFailure::kNoAnswer, "the coordinator at " + endpoint + " does not answer"};
    return std::nullopt;
  };
  if (!socket.send(zmq::buffer(bytes), zmq::send_flags::none)) return noAnswer();
  zmq::pollitem_t items[] = {{socket.handle(), 0, ZMQ_POLLIN, 0}, {watch.monitor().handle(), 0, ZMQ_POLLIN, 0}};
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + timeout;
  // Nothing listening may be a coordinator still starting (`ribfarm run` asks at once): it
  // counts once it lasts, while a refused handshake never comes right by waiting.
  const auto listening = start + std::min(timeout, kNothingListeningGrace);
  std::optional<ConnectFailure> nothing;
  while (true) {
    const auto now = std::chrono::steady_clock::now();
    if (nothing && now >= listening) {
      if (failure) *failure = std::move(*nothing);
      return std::nullopt;
    }
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>((nothing ? listening : deadline) - now);
    if (left.count() <= 0) return noAnswer();
    if (!pollFor(items, 2, left + std::chrono::milliseconds(1))) return noAnswer();
    if (items[0].revents & ZMQ_POLLIN)
      if (auto in = receiveEnvelope(socket, false)) return std::move(in->envelope);
    if (items[1].revents & ZMQ_POLLIN) {
      bool handshook = false;
      auto why = watch.read(&handshook);
      if (handshook) nothing.reset();
      if (why && why->kind == ConnectFailure::kNothingListening) {
        nothing = std::move(why);
      } else if (why) {
        if (failure) *failure = std::move(*why);
        return std::nullopt;
      }
    }
  }
}

}  // namespace ribfarm::proto
