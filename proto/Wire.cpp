#include "Wire.h"

#include <cerrno>
#include <cstdio>

namespace ribfarm::farm {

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
                                        const AdmitMessage& admit) {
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
  if (router && choseRoutingId(in.peer, part)) {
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

std::optional<ribfarm::v1::Envelope> callCoordinator(zmq::context_t& context, const std::string& endpoint,
                                                     ribfarm::v1::Envelope request,
                                                     std::chrono::milliseconds timeout,
                                                     const CurveClientKeys* curve) {
  zmq::socket_t socket(context, zmq::socket_type::dealer);
  socket.set(zmq::sockopt::linger, 0);
  if (curve) applyCurveClient(socket, *curve);
  socket.connect(endpoint);
  request.set_version(kProtocolVersion);
  std::string bytes = request.SerializeAsString();
  if (!socket.send(zmq::buffer(bytes), zmq::send_flags::none)) return std::nullopt;
  zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    if (!pollFor(&item, 1, left)) return std::nullopt;
    if (item.revents & ZMQ_POLLIN)
      if (auto in = receiveEnvelope(socket, false)) return std::move(in->envelope);
  }
}

}  // namespace ribfarm::farm
