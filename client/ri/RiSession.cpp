#include "client/ri/RiSession.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "client/ri/RiError.h"

namespace ribfarm::ri {
namespace {

struct Session {
  // Destroyed at exit (also after RiErrorAbort), which flushes what each context has written.
  std::vector<std::unique_ptr<Context>> open;
  Context* current = nullptr;
  OutputOptions next;
};

Session& session() {
  static Session s;
  return s;
}

// The word a "rib" option value points at. RISpec passes a string as a pointer to an RtString,
// but `RiOption("rib", "format", &"binary", RI_NULL)` in C points at the characters
// themselves. The characters are compared with the known words first, byte by byte up to the
// first difference: at most 7 bytes, which either form holds. (Another word given the second
// way cannot be told from a pointer, and is read as one.)
std::string_view ribOptionWord(const void* value) {
  const char* bytes = static_cast<const char*>(value);
  for (std::string_view word : {"ascii", "binary", "none", "gzip"})
    if (std::strncmp(bytes, word.data(), word.size() + 1) == 0) return word;
  RtString s = *static_cast<const RtString*>(value);
  return s ? std::string_view(s) : std::string_view();
}

}  // namespace

Context& currentContext() {
  Context* c = session().current;
  if (!c) throw RiError(RIE_NOTSTARTED, RIE_ERROR, "called outside RiBegin/RiEnd");
  return *c;
}

void beginContext(RtToken name) {
  std::string target = name ? name : "";
  OutputOptions options = session().next;
  if (target.ends_with(".gz")) options.gzip = true;
  Session& s = session();
  s.open.push_back(std::make_unique<Context>(target, options));
  s.current = s.open.back().get();
}

void endContext() {
  Session& s = session();
  auto it = std::find_if(s.open.begin(), s.open.end(), [&](const auto& c) { return c.get() == s.current; });
  if (it == s.open.end()) throw RiError(RIE_NOTSTARTED, RIE_ERROR, "no context to end");
  std::unique_ptr<Context> ending = std::move(*it);
  s.open.erase(it);
  s.current = nullptr;
  ending->end();
}

RtContextHandle currentContextHandle() { return session().current; }

void switchContext(RtContextHandle handle) {
  Session& s = session();
  auto it = std::find_if(s.open.begin(), s.open.end(), [&](const auto& c) { return c.get() == handle; });
  if (it == s.open.end()) throw RiError(RIE_BADHANDLE, RIE_ERROR, "not an open context");
  s.current = it->get();
}

void setOutputOptions(const ParamsIn& params) {
  Session& s = session();
  if (params.n < 0 || (params.n > 0 && (!params.tokens || !params.values)))
    throw RiError(RIE_MISSINGDATA, RIE_ERROR, "malformed parameter list");
  // Tokens resolve as in any parameter list ("string format" too): the context's
  // declarations, or the standard ones before RiBegin.
  static const rib::DeclarationTable standard;
  const rib::DeclarationTable& declarations = s.current ? s.current->declarations() : standard;
  OutputOptions next = s.next;
  for (RtInt k = 0; k < params.n; ++k) {
    RtToken token = params.tokens[k];
    auto parsed = token ? declarations.resolve(token) : std::nullopt;
    std::string_view name = parsed && parsed->decl.type == rib::ValueType::String ? parsed->name : std::string_view();
    if (!params.values[k]) throw RiError(RIE_MISSINGDATA, RIE_ERROR, "\"rib\" option without a value");
    std::string_view word = ribOptionWord(params.values[k]);
    if (name == "format" && (word == "ascii" || word == "binary"))
      next.encoding = word == "binary" ? rib::RibEncoding::Binary : rib::RibEncoding::Ascii;
    else if (name == "compression" && (word == "none" || word == "gzip"))
      next.gzip = word == "gzip";
    else
      throw RiError(RIE_BADTOKEN, RIE_ERROR, "\"rib\" option \"" + std::string(token ? token : "") + "\" must be \"format\" \"ascii\"|\"binary\" or \"compression\" \"none\"|\"gzip\"");
  }
  s.next = next;
}

}  // namespace ribfarm::ri
