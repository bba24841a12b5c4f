#include "server/StandbyEndpoint.h"

#include "proto/Wire.h"
#include "server/MessageLimits.h"

namespace ribfarm::server {
namespace v1 = ribfarm::v1;

StandbyEndpoint::StandbyEndpoint(const std::string& endpoint, const CurveServerSettings& curve, CurveAuth::Log log)
    : router_(context_, zmq::socket_type::router) {
  router_.set(zmq::sockopt::linger, 0);
  // A result's tile is not read to be refused: a larger message drops its connection, and
  // the worker's next heartbeat hears where the leader is.
  router_.set(zmq::sockopt::maxmsgsize, int64_t(kSmallMessageBytes));
  auth_ = secureRouter(context_, router_, endpoint, curve, std::move(log));
  router_.bind(endpoint);
}

StandbyEndpoint::~StandbyEndpoint() {
  router_.close();
  auth_.reset();
  context_.close();  // waits for the socket's close: its address is free after
}

void StandbyEndpoint::serve(const std::string& leader, std::chrono::milliseconds wait) {
  zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
  if (!proto::pollFor(&item, 1, wait)) return;
  for (int n = 0; n < 1024; ++n) {
    auto in = proto::receiveEnvelope(router_, true);
    if (!in) {
      if (!(router_.get(zmq::sockopt::events) & ZMQ_POLLIN)) return;
      continue;
    }
    v1::Envelope out;
    out.mutable_not_leader()->set_leader(leader);
    out.mutable_not_leader()->set_reason(leader.empty() ? "this coordinator is a standby and no coordinator leads now"
                                                        : "this coordinator is a standby; the leader is " + leader);
    proto::sendEnvelope(router_, std::move(out), in->peer);
    ++answered_;
  }
}

}  // namespace ribfarm::server
