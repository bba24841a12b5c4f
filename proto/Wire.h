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

#include "CurveKeys.h"
#include "ribfarm.pb.h"

namespace ribfarm::farm {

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
std::optional<Incoming> receiveEnvelope(zmq::socket_t& socket, bool router, std::string* dropped = nullptr,
                                        const AdmitMessage& admit = {});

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

// A request from a client: sends `request` on a fresh DEALER connected to `endpoint` (with
// CURVE when `curve` is given) and waits up to `timeout` for the reply.
std::optional<ribfarm::v1::Envelope> callCoordinator(zmq::context_t& context, const std::string& endpoint,
                                                     ribfarm::v1::Envelope request,
                                                     std::chrono::milliseconds timeout,
                                                     const CurveClientKeys* curve = nullptr);

}  // namespace ribfarm::farm
