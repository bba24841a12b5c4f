#include "server/web/CoordinatorLink.h"

#include <algorithm>

#include "proto/Wire.h"

namespace ribfarm::web {
namespace v1 = ribfarm::v1;

CoordinatorLink::CoordinatorLink(zmq::context_t& context, std::string endpoint, std::string peers)
    : context_(context), endpoint_(std::move(endpoint)), peers_(std::move(peers)) {
  connect();
}

CoordinatorLink::~CoordinatorLink() = default;

void CoordinatorLink::connect() {
  socket_ = zmq::socket_t(context_, zmq::socket_type::dealer);
  socket_.set(zmq::sockopt::linger, 0);
  socket_.set(zmq::sockopt::routing_id, peers_ + std::to_string(++connections_));
  socket_.connect(endpoint_);
}

std::optional<v1::Envelope> CoordinatorLink::ask(v1::Envelope request, std::chrono::milliseconds timeout) {
  std::lock_guard lock(mutex_);
  if (closing_) return std::nullopt;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  if (!proto::sendEnvelope(socket_, std::move(request))) {
    connect();
    return std::nullopt;
  }
  for (auto now = std::chrono::steady_clock::now(); now < deadline && !closing_; now = std::chrono::steady_clock::now()) {
    zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
    // In slices, so close() is heard within one.
    const auto slice = std::min<std::chrono::milliseconds>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now),
                                                           std::chrono::milliseconds(100));
    if (!proto::pollFor(&item, 1, slice)) continue;
    auto in = proto::receiveEnvelope(socket_, false);
    // Heartbeats are for workers; the coordinator sends a client none, but nothing else counts.
    if (in && !in->envelope.has_heartbeat()) return std::move(in->envelope);
  }
  connect();
  return std::nullopt;
}

}  // namespace ribfarm::web
