#pragma once
// One request from RIB text, for tests that build a shape straight from a request.
#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "renderer/rib/RibReader.h"

namespace ribfarm::render::testing {

// The first request of a RIB text; the reader must accept it without complaint.
inline rib::Request parseRequest(std::string_view text) {
  struct Collector : rib::RequestHandler {
    std::vector<rib::Request> requests;
    void request(const rib::Request& r) override { requests.push_back(r); }
  } collector;
  rib::RibReader reader(collector, [](const rib::Diagnostic& d) { ADD_FAILURE() << d.format(); });
  reader.feed(text.data(), text.size());
  reader.finish();
  EXPECT_EQ(collector.requests.size(), 1u) << text;
  return collector.requests.empty() ? rib::Request{} : collector.requests.front();
}

}  // namespace ribfarm::render::testing
