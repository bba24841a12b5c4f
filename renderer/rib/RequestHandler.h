#pragma once
// What a RIB reader drives: the writer, the validator, the graphics-state machine and the
// farm's scanners each take every request through one method and tell them apart by id.
#include <string_view>

#include "renderer/rib/Request.h"

namespace ribfarm::rib {

class RequestHandler {
 public:
  virtual ~RequestHandler() = default;

  virtual void request(const Request&) {}
  // A comment line. Structure comments ("##RenderMan RIB", "##Frames 10") come with
  // `structure` set and the text after the "##".
  virtual void comment(std::string_view /*text*/, bool /*structure*/, const SourceLocation&) {}
};

}  // namespace ribfarm::rib
