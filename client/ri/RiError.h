#pragma once
// Errors of the C API: reported through the current RtErrorHandler with RISpec codes and
// severities. Inside the library a request that cannot be written throws RiError; every C
// entry point runs its body under `guarded`, so no exception crosses the C boundary.
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "client/ri/ri.h"

namespace ribfarm::ri {

class RiError : public std::runtime_error {
 public:
  RiError(RtInt code, RtInt severity, const std::string& message)
      : std::runtime_error(message), code_(code), severity_(severity) {}
  RtInt code() const { return code_; }
  RtInt severity() const { return severity_; }

 private:
  RtInt code_;
  RtInt severity_;
};

// Sets RiLastError and calls the current handler with "RiFUNCTION: message". `function` is
// the Ri function's name without "Ri", which for most functions is the request's name.
void report(RtInt code, RtInt severity, std::string_view function, std::string_view message);

void setErrorHandler(RtErrorHandler handler);
// "ignore", "print" or "abort" for RiErrorIgnore, RiErrorPrint and RiErrorAbort: what an
// ErrorHandler request can name.
std::optional<std::string_view> standardErrorHandlerName(RtErrorHandler handler);

// Runs body(); an error it throws is reported for `function` and `fallback` returned instead.
template <class Result, class Body>
Result guarded(std::string_view function, Result fallback, Body&& body) noexcept {
  try {
    return body();
  } catch (const RiError& e) {
    report(e.code(), e.severity(), function, e.what());
  } catch (const std::bad_alloc&) {
    report(RIE_NOMEM, RIE_SEVERE, function, "out of memory");
  } catch (const std::exception& e) {
    report(RIE_BUG, RIE_SEVERE, function, e.what());
  }
  return fallback;
}

template <class Body>
void guarded(std::string_view function, Body&& body) noexcept {
  guarded(function, 0, [&] {
    body();
    return 0;
  });
}

}  // namespace ribfarm::ri
