// A connection watch that ends before its socket (as a request's does when it returns, or a
// worker's when it moves to another coordinator) leaves the context's sockets working: a
// request made after it still goes out once the coordinator listens.
#include <gtest/gtest.h>

#include <filesystem>
#include <zmq.hpp>

#include "proto/Wire.h"
#include "tests/support/ScratchDir.h"

using namespace std::chrono_literals;

namespace {

// The next message `router` receives within `timeout`: its last frame; empty when none comes.
std::string receivedWithin(zmq::socket_t& router, std::chrono::milliseconds timeout) {
  zmq::pollitem_t items[] = {{router.handle(), 0, ZMQ_POLLIN, 0}};
  if (zmq::poll(items, 1, timeout) <= 0) return {};
  zmq::message_t part;
  do {
    if (!router.recv(part, zmq::recv_flags::dontwait)) return {};
  } while (part.more());
  return part.to_string();
}

}  // namespace

TEST(ConnectionWatch, EndingBeforeItsSocketLeavesTheContextsIoWorking) {
  ribfarm::testing::ScratchDir dir("ribfarm-watch");
  const std::string endpoint = "ipc://" + dir.path + "/coordinator";
  zmq::context_t clientContext;
  zmq::socket_t dealer(clientContext, zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::linger, 0);
  {
    ribfarm::proto::ConnectionWatch watch(clientContext, dealer, endpoint, nullptr, "client");
    dealer.connect(endpoint);  // nothing listens yet: libzmq retries
  }
  // The socket's connection goes on after its watch has gone: it retries, then handshakes,
  // each an event for the monitor.
  ASSERT_TRUE(dealer.send(zmq::str_buffer("request"), zmq::send_flags::dontwait));
  zmq::context_t coordinatorContext;
  zmq::socket_t coordinator(coordinatorContext, zmq::socket_type::router);
  coordinator.set(zmq::sockopt::linger, 0);
  coordinator.bind(endpoint);
  EXPECT_EQ(receivedWithin(coordinator, 10s), "request");

  // A new request of the same context goes out too.
  zmq::socket_t next(clientContext, zmq::socket_type::dealer);
  next.set(zmq::sockopt::linger, 0);
  ribfarm::proto::ConnectionWatch watch(clientContext, next, endpoint, nullptr, "client");
  next.connect(endpoint);
  ASSERT_TRUE(next.send(zmq::str_buffer("next request"), zmq::send_flags::dontwait));
  EXPECT_EQ(receivedWithin(coordinator, 10s), "next request");
}
