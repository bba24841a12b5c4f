#pragma once
// Where a bound shader's warning() and error() calls go (OSL's names): the diagnostics of
// the RIB request that bound it, each distinct text once per instance, however many points
// and threads say it; so a check of a parameter costs one line, not one per shading point.
#include <mutex>
#include <set>
#include <string>

#include "renderer/rib/Diagnostics.h"

namespace ribfarm::slexec {

class ShaderMessages {
 public:
  // `label` names the shader in every message: `shader "cielo" (shaders/thesis/cielo.sl)`.
  ShaderMessages(rib::DiagnosticSink sink, rib::SourceLocation where, std::string request, std::string label);
  void report(rib::Severity severity, const std::string& text);

 private:
  static constexpr size_t kMostTexts = 100;  // then one notice: a message in a loop stays bounded
  rib::DiagnosticSink sink_;
  rib::SourceLocation where_;
  std::string request_, label_;
  std::mutex mutex_;
  std::set<std::string> said_;
};

}  // namespace ribfarm::slexec
