#include "renderer/rib/Diagnostics.h"

#include "renderer/rib/PrintableText.h"

namespace ribfarm::rib {

std::string_view errorCodeName(ErrorCode c) {
  switch (c) {
    case ErrorCode::NoError: return "RIE_NOERROR";
    case ErrorCode::NoMem: return "RIE_NOMEM";
    case ErrorCode::System: return "RIE_SYSTEM";
    case ErrorCode::NoFile: return "RIE_NOFILE";
    case ErrorCode::BadFile: return "RIE_BADFILE";
    case ErrorCode::Version: return "RIE_VERSION";
    case ErrorCode::DiskFull: return "RIE_DISKFULL";
    case ErrorCode::Incapable: return "RIE_INCAPABLE";
    case ErrorCode::Unimplement: return "RIE_UNIMPLEMENT";
    case ErrorCode::Limit: return "RIE_LIMIT";
    case ErrorCode::Bug: return "RIE_BUG";
    case ErrorCode::NotStarted: return "RIE_NOTSTARTED";
    case ErrorCode::Nesting: return "RIE_NESTING";
    case ErrorCode::NotOptions: return "RIE_NOTOPTIONS";
    case ErrorCode::NotAttribs: return "RIE_NOTATTRIBS";
    case ErrorCode::NotPrims: return "RIE_NOTPRIMS";
    case ErrorCode::IllState: return "RIE_ILLSTATE";
    case ErrorCode::BadMotion: return "RIE_BADMOTION";
    case ErrorCode::BadSolid: return "RIE_BADSOLID";
    case ErrorCode::BadToken: return "RIE_BADTOKEN";
    case ErrorCode::Range: return "RIE_RANGE";
    case ErrorCode::Consistency: return "RIE_CONSISTENCY";
    case ErrorCode::BadHandle: return "RIE_BADHANDLE";
    case ErrorCode::NoShader: return "RIE_NOSHADER";
    case ErrorCode::MissingData: return "RIE_MISSINGDATA";
    case ErrorCode::Syntax: return "RIE_SYNTAX";
    case ErrorCode::Math: return "RIE_MATH";
  }
  return "RIE_BUG";
}

std::string_view severityName(Severity s) {
  switch (s) {
    case Severity::Info: return "info";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
    case Severity::Severe: return "severe";
  }
  return "error";
}

std::string Diagnostic::format() const {
  std::string out;
  // Diagnostics about a whole frame (a light, a display) have no place in the stream.
  bool placed = !where.file.empty() || where.line > 0 || where.offset > 0;
  if (placed) {
    out = where.file.empty() ? std::string("<stream>") : where.file;
    out += ':';
    out += where.line > 0 ? std::to_string(where.line) : "byte " + std::to_string(where.offset);
    out += ": ";
  }
  if (!request.empty()) {
    out += request;
    out += ": ";
  }
  if (severity != Severity::Error) {
    out += severityName(severity);
    out += ": ";
  }
  out += message;
  // Escaped here, where every diagnostic's text is made, whoever quoted the input in it.
  return printableText(out);
}

void report(const DiagnosticSink& sink, const SourceLocation& where, std::string_view request, ErrorCode code,
            Severity severity, std::string message) {
  if (!sink) return;
  Diagnostic d;
  d.code = code;
  d.severity = severity;
  d.where = where;
  d.request = std::string(request);
  d.message = std::move(message);
  sink(d);
}

void report(const DiagnosticSink& sink, const Request& about, ErrorCode code, Severity severity, std::string message) {
  report(sink, about.where, about.name(), code, severity, std::move(message));
}

}  // namespace ribfarm::rib
