#pragma once
// One Envelope per ZeroMQ message. A ROUTER socket prefixes the peer's identity frame; a
// DEALER sends and receives the envelope alone. Messages of another protocol version, or
// that do not parse, are dropped with a reason rather than acted on.
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <zmq.hpp>

#include "proto/CurveKeys.h"
#include "proto/ribfarm.pb.h"

namespace ribfarm::proto {

constexpr uint32_t kProtocolVersion = 1;
// Paranoid Pirate: a heartbeat every second both ways; a peer silent for three is gone.
constexpr std::chrono::milliseconds kHeartbeatInterval{1000};
constexpr int kHeartbeatLiveness = 3;

struct Incoming {
  std::string peer;  // ROUTER: the sender's identity; DEALER: empty
  ribfarm::v1::Envelope envelope;
};

// Sends `e` (its version set here). Returns false when the socket would block or fails.
bool sendEnvelope(zmq::socket_t& socket, ribfarm::v1::Envelope e, const std::string& peer = {});
// Receives one message without waiting; nullopt when none is ready or it is not ours
// (`dropped` then says why, when set).
// `admit`, when given, sees the sender and the message's bytes before they are parsed: what it
// returns (not "") drops the message unparsed, for that reason.
using AdmitMessage = std::function<std::string(const std::string& peer, std::string_view bytes)>;
// A ROUTER's peers whose routing id starts with `inprocPeers` (not empty) are served though
// they chose it: in-process clients, which have no handshake and so no metadata to show, are
// given ids that start with a secret only their process knows.
std::optional<Incoming> receiveEnvelope(zmq::socket_t& socket, bool router, std::string* dropped = nullptr,
                                        const AdmitMessage& admit = {}, std::string_view inprocPeers = {});

// `text` with every byte that is not part of valid UTF-8 written as "\xNN". Protobuf string
// fields must hold UTF-8, or the receiving side drops the whole message; diagnostics quote
// the RIB they complain about, which may be any bytes.
std::string utf8Text(std::string_view text);
// Text a peer chose (a worker's host name) as it may be logged and listed: valid UTF-8 with
// control characters (newlines, ANSI escapes) as "\xNN", cut to `maxBytes` of the original.
std::string peerText(std::string_view text, size_t maxBytes = 256);

// zmq::poll that returns false, instead of throwing, when a signal interrupts it (the
// daemons stop on SIGTERM between polls).
bool pollFor(zmq::pollitem_t* items, size_t count, std::chrono::milliseconds timeout);

// Why a connection to the coordinator gets nowhere, as a client or worker can tell within a
// second or two instead of waiting out a timeout.
struct ConnectFailure {
  enum Kind {
    kNoAnswer,         // connected, but no reply within the timeout
    kNothingListening, // a plain TCP (or ipc) connect to the endpoint fails
    kKeysRefused,      // the CURVE handshake failed: the key is not admitted, or the coordinator's key is wrong
    kCurveRequired,    // a peer without keys, and the coordinator talks only CURVE
    kCurveUnexpected,  // a peer with keys, and the coordinator talks plain
    kNotZeroMq,        // something else listens there (the handshake failed or was closed)
  };
  Kind kind = kNoAnswer;
  std::string message;  // names the endpoint and what to do
};

// Watches a DEALER's connections with a ZeroMQ socket monitor. Made before the socket
// connects; `monitor()` is polled with the socket, and `read()` says what went wrong (a
// failed TCP connect is checked with a plain connect to the endpoint, which gives the
// system's reason). `curve` is the socket's CURVE keys (null: plain), whose public key a
// refusal names; `peer` names the one connecting in messages ("client", "worker").
// The socket must outlive the watch: ending, the watch stops the monitor first, since
// libzmq sends an event with a blocking send from the context's I/O thread, and one sent
// with no reader left stops every socket of that context for good.
class ConnectionWatch {
 public:
  ConnectionWatch(zmq::context_t& context, zmq::socket_t& socket, std::string endpoint, const CurveClientKeys* curve,
                  std::string peer);
  ~ConnectionWatch();
  ConnectionWatch(const ConnectionWatch&) = delete;
  ConnectionWatch& operator=(const ConnectionWatch&) = delete;
  zmq::socket_t& monitor() { return monitor_; }
  // Reads the events that are ready: the failure they show, if any; `handshook` is set when
  // a handshake succeeded.
  std::optional<ConnectFailure> read(bool* handshook = nullptr);

 private:
  void* socket_;  // the watched socket's handle
  zmq::socket_t monitor_;
  std::string endpoint_;
  bool curve_;
  std::string publicKey_;  // this side's, with CURVE
  std::string peer_;
  std::optional<std::string> mechanism_;  // the peer's, once asked for
};

// A request from a client: sends `request` on a fresh DEALER connected to `endpoint` (with
// CURVE when `curve` is given) and waits up to `timeout` for the reply. Without one,
// `failure` (when given) says why: keys refused and CURVE required as soon as the handshake
// shows them, nothing listening once connects have failed for 1.5 s (a coordinator just
// started gets that long to bind; a connect that hangs counts as failed), and only a
// connection that works but is not answered waits out the timeout.
std::optional<ribfarm::v1::Envelope> callCoordinator(zmq::context_t& context, const std::string& endpoint,
                                                     ribfarm::v1::Envelope request,
                                                     std::chrono::milliseconds timeout,
                                                     const CurveClientKeys* curve = nullptr,
                                                     ConnectFailure* failure = nullptr);

}  // namespace ribfarm::proto
