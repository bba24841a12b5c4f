#include "client/ri/RiParams.h"

#include <new>
#include <string>

#include "client/ri/RiError.h"

namespace ribfarm::ri {

VarArgParams::VarArgParams(va_list args, std::string_view function) noexcept {
  try {
    while (RtToken token = va_arg(args, RtToken)) {
      tokens_.push_back(token);
      values_.push_back(va_arg(args, RtPointer));
    }
    count_ = RtInt(tokens_.size());
  } catch (const std::bad_alloc&) {
    report(RIE_NOMEM, RIE_SEVERE, function, "out of memory collecting the parameter list");
    count_ = -1;
  }
}

rib::ParamList convertParams(std::string_view function, const ParamsIn& in, const rib::DeclarationTable& declarations,
                             const rib::PrimitiveCounts& counts, int colorComponents) {
  if (in.n < 0) throw RiError(RIE_RANGE, RIE_ERROR, "negative parameter count " + std::to_string(in.n));
  if (in.n > 0 && (!in.tokens || !in.values))
    throw RiError(RIE_MISSINGDATA, RIE_ERROR, "a parameter count of " + std::to_string(in.n) + " but no token or value array");
  rib::ParamList out;
  for (RtInt k = 0; k < in.n; ++k) {
    RtToken token = in.tokens[k];
    if (!token) {
      report(RIE_BADTOKEN, RIE_ERROR, function, "parameter " + std::to_string(k) + " has no token; skipped");
      continue;
    }
    auto parsed = declarations.resolve(token);
    if (!parsed) {
      bool looksInline = std::string_view(token).find_first_of(" \t") != std::string_view::npos;
      report(RIE_BADTOKEN, RIE_ERROR, function,
             std::string(looksInline ? "malformed inline declaration \"" : "undeclared parameter \"") + token + "\"; skipped");
      continue;
    }
    const void* value = in.values[k];
    if (!value) {
      report(RIE_MISSINGDATA, RIE_ERROR, function, std::string("parameter \"") + token + "\" has no value; skipped");
      continue;
    }
    rib::Parameter& p = out.emplace_back();
    p.token = token;
    p.name = std::string(parsed->name);
    p.decl = parsed->decl;
    size_t n = rib::expectedValueCount(p.decl, counts, colorComponents);
    switch (p.decl.storage()) {
      case rib::Storage::Floats: {
        const auto* v = static_cast<const RtFloat*>(value);
        p.value = rib::FloatArray(v, v + n);
        break;
      }
      case rib::Storage::Ints: {
        const auto* v = static_cast<const RtInt*>(value);
        p.value = rib::IntArray(v, v + n);
        break;
      }
      case rib::Storage::Strings: {
        const auto* v = static_cast<const RtString*>(value);
        rib::StringArray strings;
        for (size_t i = 0; i < n && v[i]; ++i) strings.emplace_back(v[i]);
        if (strings.size() != n) {
          report(RIE_MISSINGDATA, RIE_ERROR, function, std::string("parameter \"") + token + "\" has a NULL string; skipped");
          out.pop_back();
          continue;
        }
        p.value = std::move(strings);
        break;
      }
    }
  }
  return out;
}

}  // namespace ribfarm::ri
