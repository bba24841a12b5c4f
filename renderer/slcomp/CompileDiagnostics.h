#pragma once
// The compiler's messages, all of them from one pass: errors and warnings in source order,
// each "FILE:LINE:COL: error: message". An error stops code generation, never the pass: the
// parser and the checker go on, so a user sees every mistake at once.
#include <string>
#include <vector>

#include "renderer/slcomp/SourceLocation.h"

namespace ribfarm::slcomp {

enum class DiagnosticLevel { Warning, Error };

struct Diagnostic {
  DiagnosticLevel level;
  SourceLocation where;
  std::string message;
  std::string format() const;
};

class Diagnostics {
 public:
  // Beyond this many errors the rest are counted, not kept (a binary file fed to the compiler
  // would otherwise give one per byte).
  static constexpr size_t kMaxKept = 100;

  void error(const SourceLocation& where, std::string message);
  void warning(const SourceLocation& where, std::string message);

  size_t errorCount() const { return errors_; }
  bool hasErrors() const { return errors_ > 0; }
  const std::vector<Diagnostic>& all() const { return kept_; }
  // Every kept message, one per line, and a last line for those not kept.
  std::string format() const;

 private:
  void add(DiagnosticLevel level, const SourceLocation& where, std::string message);
  std::vector<Diagnostic> kept_;
  size_t errors_ = 0;
  size_t dropped_ = 0;
};

}  // namespace ribfarm::slcomp
