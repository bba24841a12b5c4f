#include "RiSession.h"

#include <algorithm>
#include <string>
#include <memory>
#include <string_view>
#include <vector>

#include "RiError.h"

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

constexpr std::string_view kCoordinatorScheme = "ribfarm://";

}  // namespace

Context& currentContext() {
  Context* c = session().current;
  if (!c) throw RiError(RIE_NOTSTARTED, RIE_ERROR, "called outside RiBegin/RiEnd");
  return *c;
}

void beginContext(RtToken name) {
  std::string target = name ? name : "";
  if (target.starts_with(kCoordinatorScheme))
    throw RiError(RIE_UNIMPLEMENT, RIE_ERROR, "\"" + target + "\": streaming to a coordinator is not available yet");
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
  // Tokens resolve as in any parameter list: the context's declarations, or the standard ones.
  static const rib::DeclarationTable standard;
  const rib::DeclarationTable& declarations = s.current ? s.current->declarations() : standard;
  OutputOptions next = s.next;
  for (const rib::Parameter& p : convertParams("Option", params, declarations, {}, 3)) {
    const auto* value = p.strings();
    std::string_view v = value && value->size() == 1 ? std::string_view((*value)[0]) : std::string_view();
    if (p.name == "format" && (v == "ascii" || v == "binary"))
      next.encoding = v == "binary" ? rib::RibEncoding::Binary : rib::RibEncoding::Ascii;
    else if (p.name == "compression" && (v == "none" || v == "gzip"))
      next.gzip = v == "gzip";
    else
      throw RiError(RIE_BADTOKEN, RIE_ERROR, "\"rib\" option \"" + p.token + "\" must be \"format\" \"ascii\"|\"binary\" or \"compression\" \"none\"|\"gzip\"");
  }
  s.next = next;
}

}  // namespace ribfarm::ri
