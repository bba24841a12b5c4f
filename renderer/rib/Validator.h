#pragma once
// Checks what the graphics-state machine takes as given: each primitive's data against its
// shape (variable lengths per storage class, index counts, subdivision tags, trim curves,
// required positions) and the names it passes on uninterpreted (the value sets of
// Requests.ri: filters, projections, subdivision schemes).
// Option and attribute values, nesting, scopes and handles are checked by the graphics state
// (renderer/state), which refuses what it cannot use; `ribtool check` runs both.
#include <vector>

#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/PrimitiveCounts.h"
#include "renderer/rib/ReaderLimits.h"
#include "renderer/rib/RequestHandler.h"

namespace ribfarm::rib {

class Validator : public RequestHandler {
 public:
  explicit Validator(DiagnosticSink sink, ReaderLimits limits = {});

  void request(const Request& r) override;
  size_t errorCount() const { return errors_; }

 private:
  void error(const Request& r, ErrorCode code, std::string message);
  void checkParams(const Request& r);
  void checkValues(const Request& r);
  void checkSubdivisionTags(const Request& r);
  // The values Requests.ri allows a string argument.
  void checkValue(const Request& r, const ValueSet& set);

  DiagnosticSink sink_;
  ReaderLimits limits_;
  size_t errors_ = 0;
  // The state that decides how many values a variable has: Basis steps (an attribute, so
  // saved by AttributeBegin) and ColorSamples (an option).
  std::vector<BasisSteps> basis_{BasisSteps{}};
  int colorComponents_ = 3;
};

}  // namespace ribfarm::rib
