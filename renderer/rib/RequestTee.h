#pragma once
// Hands every request and comment to several handlers in turn (e.g. a validator and the
// graphics-state machine reading the same stream).
#include <vector>

#include "renderer/rib/RequestHandler.h"

namespace ribfarm::rib {

class RequestTee : public RequestHandler {
 public:
  explicit RequestTee(std::vector<RequestHandler*> handlers) : handlers_(std::move(handlers)) {}
  void request(const Request& r) override {
    for (RequestHandler* h : handlers_) h->request(r);
  }
  void comment(std::string_view text, bool structure, const SourceLocation& where) override {
    for (RequestHandler* h : handlers_) h->comment(text, structure, where);
  }

 private:
  std::vector<RequestHandler*> handlers_;
};

}  // namespace ribfarm::rib
