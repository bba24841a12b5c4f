// The C entry points written by hand: contexts, the calls that write no request, and the
// requests Requests.ri marks custom. RiRequests.cpp (generated) has every other request.
#include <cstdarg>
#include <cstdio>
#include <string>
#include <unordered_set>

#include "client/ri/RiCall.h"
#include "client/ri/RiProcedurals.h"
#include "client/ri/ri.h"

namespace ribfarm::ri {
namespace {

// The names RiDeclare returns: they must stay valid for as long as the program uses them.
RtToken internToken(const std::string& name) {
  static std::unordered_set<std::string> names;
  return names.insert(name).first->c_str();
}

std::string formatRecord(const char* format, va_list args) {
  if (!format) throw RiError(RIE_MISSINGDATA, RIE_ERROR, "NULL format");
  va_list sizing;
  va_copy(sizing, args);
  int n = std::vsnprintf(nullptr, 0, format, sizing);
  va_end(sizing);
  if (n < 0) throw RiError(RIE_SYNTAX, RIE_ERROR, "bad format string");
  std::string out(size_t(n) + 1, '\0');
  std::vsnprintf(out.data(), out.size(), format, args);
  out.resize(size_t(n));
  return out;
}

}  // namespace
}  // namespace ribfarm::ri

using namespace ribfarm::ri;
using ribfarm::rib::RequestId;

extern "C" {

// ---- contexts ---------------------------------------------------------------------------

RtVoid RiBegin(RtToken name) {
  guarded("Begin", [&] { beginContext(name); });
}

RtVoid RiEnd(void) {
  guarded("End", [] { endContext(); });
}

RtContextHandle RiGetContext(void) { return currentContextHandle(); }

RtVoid RiContext(RtContextHandle handle) {
  guarded("Context", [&] { switchContext(handle); });
}

// ---- requests marked custom -------------------------------------------------------------

RtToken RiDeclare(RtString name, RtString declaration) {
  return guarded("Declare", RtToken(nullptr), [&] {
    Context& c = currentContext();
    std::string n = text(name), d = text(declaration);
    if (!c.declarations().declare(n, d))
      throw RiError(RIE_SYNTAX, RIE_ERROR, "malformed declaration \"" + d + "\" for \"" + n + "\"");
    c.write(ribfarm::rib::Request{RequestId::Declare, {n, d}, {}, {}});
    return internToken(n);
  });
}

RtVoid RiErrorHandler(RtErrorHandler handler) {
  if (!guarded("ErrorHandler", false, [&] {
        if (!handler) throw RiError(RIE_MISSINGDATA, RIE_ERROR, "NULL handler");
        setErrorHandler(handler);
        return true;
      }))
    return;
  // The renderer reading the RIB can only be told about the standard handlers.
  auto name = standardErrorHandlerName(handler);
  if (name && RiGetContext()) submit(RequestId::ErrorHandler, [&] { return Args{std::string(*name)}; });
}

RtVoid RiColorSamples(RtInt n, RtFloat nRGB[], RtFloat RGBn[]) {
  submit(RequestId::ColorSamples, [&] {
    if (n < 1) throw RiError(RIE_RANGE, RIE_ERROR, "needs at least one color sample, got " + std::to_string(n));
    return Args{floats(nRGB, 3 * n), floats(RGBn, 3 * n)};
  });
}

RtVoid RiOptionV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]) {
  // Option "rib" is for this library (the output encoding), not for the renderer.
  if (name && std::string_view(name) == "rib") guarded("Option", [&] { setOutputOptions({n, tokens, values}); });
  else submit(RequestId::Option, [&] { return Args{text(name)}; }, {n, tokens, values});
}
RtVoid RiOption(RtToken name, ...) {
  RI_COLLECT_PARAMS(name);
  RiOptionV(name, RI_PARAMS);
}

RtVoid RiSubdivisionMeshV(RtToken scheme, RtInt nfaces, RtInt nvertices[], RtInt vertices[], RtInt ntags,
                          RtToken tags[], RtInt nargs[], RtInt intargs[], RtFloat floatargs[], RtInt n,
                          RtToken tokens[], RtPointer values[]) {
  submit(RequestId::SubdivisionMesh, [&] {
    Args args{text(scheme), ints(nvertices, nfaces), ints(vertices, total(nvertices, nfaces))};
    if (ntags < 0) throw RiError(RIE_RANGE, RIE_ERROR, "negative tag count " + std::to_string(ntags));
    if (ntags == 0) return args;  // the short form
    ribfarm::rib::IntArray counts = ints(nargs, 2 * ntags);  // per tag: integers, floats
    RtInt nint = 0, nfloat = 0;
    for (RtInt k = 0; k < ntags; ++k) {
      if (counts[size_t(2 * k)] < 0 || counts[size_t(2 * k + 1)] < 0)
        throw RiError(RIE_RANGE, RIE_ERROR, "negative argument count for tag " + std::to_string(k));
      nint += counts[size_t(2 * k)];
      nfloat += counts[size_t(2 * k + 1)];
    }
    args.insert(args.end(), {strings(tags, ntags), counts, ints(intargs, nint), floats(floatargs, nfloat)});
    return args;
  }, {n, tokens, values});
}
RtVoid RiSubdivisionMesh(RtToken scheme, RtInt nfaces, RtInt nvertices[], RtInt vertices[], RtInt ntags,
                         RtToken tags[], RtInt nargs[], RtInt intargs[], RtFloat floatargs[], ...) {
  RI_COLLECT_PARAMS(floatargs);
  RiSubdivisionMeshV(scheme, nfaces, nvertices, vertices, ntags, tags, nargs, intargs, floatargs, RI_PARAMS);
}

RtVoid RiProcedural(RtPointer data, RtBound bound, RtProcSubdivFunc subdivfunc, RtProcFreeFunc freefunc) {
  writeProcedural(data, bound, subdivfunc, freefunc);
}

// ---- calls that write no request --------------------------------------------------------

RtPoint* RiTransformPoints(RtToken, RtToken, RtInt, RtPoint[]) {
  return guarded("TransformPoints", static_cast<RtPoint*>(nullptr), []() -> RtPoint* {
    currentContext();
    throw RiError(RIE_INCAPABLE, RIE_WARNING, "a RIB stream cannot transform points between coordinate systems");
  });
}

RtVoid RiArchiveRecord(RtToken type, const char* format, ...) {
  va_list args;
  va_start(args, format);
  guarded("ArchiveRecord", [&] {
    Context& c = currentContext();
    std::string kind = text(type);
    std::string record = formatRecord(format, args);
    if (kind == "comment") c.comment(record, false);
    else if (kind == "structure") c.comment(record, true);
    else if (kind == "verbatim") c.verbatim(record);
    else throw RiError(RIE_BADTOKEN, RIE_ERROR, "record type \"" + kind + "\" is not RI_COMMENT, RI_STRUCTURE or RI_VERBATIM");
  });
  va_end(args);
}

}  // extern "C"
