#include "renderer/slcomp/CompileDiagnostics.h"

#include <fmt/format.h>

namespace ribfarm::slcomp {

std::string SourceLocation::format() const {
  return fmt::format("{}:{}:{}", file ? *file : std::string("<input>"), line, column);
}

std::string Diagnostic::format() const {
  return fmt::format("{}: {}: {}", where.format(), level == DiagnosticLevel::Error ? "error" : "warning", message);
}

void Diagnostics::add(DiagnosticLevel level, const SourceLocation& where, std::string message) {
  if (level == DiagnosticLevel::Error) ++errors_;
  if (kept_.size() >= kMaxKept) {
    ++dropped_;
    return;
  }
  kept_.push_back({level, where, std::move(message)});
}

void Diagnostics::error(const SourceLocation& where, std::string message) {
  add(DiagnosticLevel::Error, where, std::move(message));
}

void Diagnostics::warning(const SourceLocation& where, std::string message) {
  add(DiagnosticLevel::Warning, where, std::move(message));
}

std::string Diagnostics::format() const {
  std::string out;
  for (const Diagnostic& d : kept_) out += d.format() + "\n";
  if (dropped_) out += fmt::format("... and {} more messages\n", dropped_);
  return out;
}

}  // namespace ribfarm::slcomp
