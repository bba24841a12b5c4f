#pragma once
// The RenderMan Interface as a C++ interface: one virtual method per request (generated from
// Requests.def). The reader drives it; the writer, the validator and the graphics-state
// machine implement it. A method that is not overridden forwards to `request()`, so an
// implementation that treats every request alike (the writer) overrides only that.
#include <string_view>

#include "Request.h"

namespace ribfarm::rib {

class RequestHandler {
 public:
  virtual ~RequestHandler() = default;

#define RIB_REQUEST(name, signature) \
  virtual void name(const Request& r) { request(r); }
#include "Requests.def"
#undef RIB_REQUEST

  // Every request not handled by its own method.
  virtual void request(const Request&) {}
  // A comment line. Structure comments ("##RenderMan RIB", "##Frames 10") come with
  // `structure` set and the text after the "##".
  virtual void comment(std::string_view /*text*/, bool /*structure*/, const SourceLocation&) {}

  // Calls the method for r.id.
  void dispatch(const Request& r);
};

inline void RequestHandler::dispatch(const Request& r) {
  switch (r.id) {
#define RIB_REQUEST(name, signature) \
  case RequestId::name: name(r); return;
#include "Requests.def"
#undef RIB_REQUEST
  }
}

}  // namespace ribfarm::rib
