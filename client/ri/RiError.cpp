#include "client/ri/RiError.h"

#include <cstdio>
#include <cstdlib>

#include "renderer/rib/Diagnostics.h"

// The RIE_ values of ri.h are the RISpec codes that the reader reports as well.
static_assert(RIE_BADTOKEN == int(ribfarm::rib::ErrorCode::BadToken) &&
              RIE_NOTSTARTED == int(ribfarm::rib::ErrorCode::NotStarted) &&
              RIE_MATH == int(ribfarm::rib::ErrorCode::Math) && RIE_SEVERE == int(ribfarm::rib::Severity::Severe));

extern "C" {

RtInt RiLastError = RIE_NOERROR;

RtVoid RiErrorIgnore(RtInt, RtInt, RtString) {}

RtVoid RiErrorPrint(RtInt code, RtInt severity, RtString message) {
  std::fprintf(stderr, "ribfarm-ri: %s (%s): %s\n",
               std::string(ribfarm::rib::errorCodeName(ribfarm::rib::ErrorCode(code))).c_str(),
               std::string(ribfarm::rib::severityName(ribfarm::rib::Severity(severity))).c_str(), message);
}

RtVoid RiErrorAbort(RtInt code, RtInt severity, RtString message) {
  RiErrorPrint(code, severity, message);
  if (severity >= RIE_ERROR) std::exit(1);
}

}  // extern "C"

namespace ribfarm::ri {
namespace {

RtErrorHandler handler = RiErrorPrint;

}  // namespace

void setErrorHandler(RtErrorHandler h) { handler = h; }

std::optional<std::string_view> standardErrorHandlerName(RtErrorHandler h) {
  if (h == RiErrorIgnore) return "ignore";
  if (h == RiErrorPrint) return "print";
  if (h == RiErrorAbort) return "abort";
  return std::nullopt;
}

void report(RtInt code, RtInt severity, std::string_view function, std::string_view message) {
  RiLastError = code;
  std::string text = "Ri";
  text += function;
  text += ": ";
  text += message;
  handler(code, severity, text.c_str());
}

}  // namespace ribfarm::ri
