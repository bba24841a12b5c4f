#include "renderer/slexec/ShaderMessages.h"

namespace ribfarm::slexec {

ShaderMessages::ShaderMessages(rib::DiagnosticSink sink, rib::SourceLocation where, std::string request, std::string label)
    : sink_(std::move(sink)), where_(std::move(where)), request_(std::move(request)), label_(std::move(label)) {}

void ShaderMessages::report(rib::Severity severity, const std::string& text) {
  std::lock_guard lock(mutex_);
  if (said_.size() > kMostTexts || !said_.insert(text).second) return;
  const bool last = said_.size() > kMostTexts;
  rib::report(sink_, where_, request_, severity == rib::Severity::Error ? rib::ErrorCode::Range : rib::ErrorCode::BadToken,
              last ? rib::Severity::Warning : severity,
              last ? label_ + " reported " + std::to_string(kMostTexts) + " different messages; its further ones are not shown"
                   : label_ + ": " + text);
}

}  // namespace ribfarm::slexec
