#include "renderer/shading/BoundParameters.h"

#include <cmath>

namespace ribfarm::shading::detail {

void reportParam(const rib::DiagnosticSink& sink, const ShaderSource& source, rib::Severity severity,
                 std::string message) {
  rib::ErrorCode code = severity == rib::Severity::Warning ? rib::ErrorCode::BadToken : rib::ErrorCode::Range;
  rib::report(sink, source.where, source.request, code, severity, std::move(message));
}

bool acceptValue(const rib::DiagnosticSink& sink, const ShaderSource& source, std::string_view name, ParamType type,
                 const ParamValue& value) {
  std::string what = "shader \"" + source.name + "\" parameter \"";
  what.append(name).append("\"");
  if (type == ParamType::String) {
    if (value.text) return true;
    reportParam(sink, source, rib::Severity::Warning, what + " needs a string; ignored");
    return false;
  }
  size_t need = type == ParamType::Float ? 1 : type == ParamType::Matrix ? 16 : 3;
  // A single number for a colour is a grey, as in the shading language.
  bool sizeOk = value.floats.size() >= need || (type == ParamType::Color && value.floats.size() == 1);
  if (!sizeOk) {
    reportParam(sink, source, rib::Severity::Warning,
                what + " needs " + std::to_string(need) + " numbers, got " + std::to_string(value.floats.size()) +
                    "; ignored");
    return false;
  }
  for (float f : value.floats)
    if (!std::isfinite(f)) {
      reportParam(sink, source, rib::Severity::Error, what + " is not finite (NaN or infinity); the default is used");
      return false;
    }
  return true;
}

}  // namespace ribfarm::shading::detail
