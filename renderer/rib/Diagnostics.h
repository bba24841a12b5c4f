#pragma once
// Errors as RISpec 3.2 defines them (ri.h error codes and severities), with where they arose.
#include <functional>
#include <string>

#include "renderer/rib/Request.h"

namespace ribfarm::rib {

// RISpec error codes (values match RIE_* in ri.h).
enum class ErrorCode : int {
  NoError = 0,
  NoMem = 1, System = 2, NoFile = 3, BadFile = 4, Version = 5, DiskFull = 6,
  Incapable = 11, Unimplement = 12, Limit = 13, Bug = 14,
  NotStarted = 23, Nesting = 24, NotOptions = 25, NotAttribs = 26, NotPrims = 27,
  IllState = 28, BadMotion = 29, BadSolid = 30,
  BadToken = 41, Range = 42, Consistency = 43, BadHandle = 44, NoShader = 45,
  MissingData = 46, Syntax = 47,
  Math = 61,
};

enum class Severity : int { Info = 0, Warning = 1, Error = 2, Severe = 3 };

std::string_view errorCodeName(ErrorCode c);    // "RIE_SYNTAX"
std::string_view severityName(Severity s);      // "error"

struct Diagnostic {
  ErrorCode code = ErrorCode::NoError;
  Severity severity = Severity::Error;
  SourceLocation where;
  std::string request;  // the request being read, or empty
  std::string message;

  // "FILE:LINE: REQUEST: message" (byte offset instead of line for binary data), with the
  // input bytes it quotes escaped (printableText).
  std::string format() const;
};

using DiagnosticSink = std::function<void(const Diagnostic&)>;

// Sends a diagnostic to `sink`, when there is one. `where` may be empty for a diagnostic
// about a whole frame (a light, a display), which then prints without a stream position.
void report(const DiagnosticSink& sink, const SourceLocation& where, std::string_view request, ErrorCode code,
            Severity severity, std::string message);
// About a request: its file, line and name.
void report(const DiagnosticSink& sink, const Request& about, ErrorCode code, Severity severity, std::string message);

}  // namespace ribfarm::rib
