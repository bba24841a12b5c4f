#include "client/ri/RiProcedurals.h"

#include <cstdlib>
#include <optional>
#include <string_view>

#include "client/ri/RiCall.h"

namespace ribfarm::ri {
namespace {

struct StandardProcedural {
  RtProcSubdivFunc function;
  std::string_view name;
  RtInt argumentCount;  // RtStrings in its data
};

const StandardProcedural kStandard[] = {
    {RiProcDelayedReadArchive, "DelayedReadArchive", 1},
    {RiProcRunProgram, "RunProgram", 2},
    {RiProcDynamicLoad, "DynamicLoad", 2},
};

const StandardProcedural* standardProcedural(RtProcSubdivFunc f) {
  for (const auto& p : kStandard)
    if (p.function == f) return &p;
  return nullptr;
}

bool writeStandard(const StandardProcedural& p, RtPointer data, const RtFloat* bound) {
  return submit(rib::RequestId::Procedural, [&] {
    return Args{std::string(p.name), strings(static_cast<RtToken*>(data), p.argumentCount), floats(bound, 6)};
  });
}

// Called directly (as a program's own subdivide function may do) rather than through
// RiProcedural, a standard procedural has no bound: it is given an infinite one.
void writeUnbounded(RtProcSubdivFunc f, RtPointer data) {
  const RtFloat inf = RtFloat(RI_INFINITY);
  const RtFloat everywhere[6] = {-inf, inf, -inf, inf, -inf, inf};
  writeStandard(*standardProcedural(f), data, everywhere);
}

}  // namespace

void writeProcedural(RtPointer data, RtBound bound, RtProcSubdivFunc subdivfunc, RtProcFreeFunc freefunc) {
  if (const StandardProcedural* p = standardProcedural(subdivfunc)) {
    writeStandard(*p, data, bound);
  } else {
    bool ready = guarded("Procedural", false, [&] {
      currentContext();
      if (!subdivfunc) throw RiError(RIE_MISSINGDATA, RIE_ERROR, "no subdivide function");
      return true;
    });
    // The graphics state changes it makes stay inside it, as in a renderer.
    if (ready && submit(rib::RequestId::AttributeBegin)) {
      subdivfunc(data, RtFloat(RI_INFINITY));
      submit(rib::RequestId::AttributeEnd);
    }
  }
  if (freefunc) freefunc(data);
}

}  // namespace ribfarm::ri

extern "C" {

using namespace ribfarm::ri;

RtVoid RiProcDelayedReadArchive(RtPointer data, RtFloat) {
  // Reading the archive now is what the renderer would do: a ReadArchive request.
  submit(ribfarm::rib::RequestId::ReadArchive, [&] { return Args{text(data ? *static_cast<RtToken*>(data) : nullptr)}; });
}

RtVoid RiProcRunProgram(RtPointer data, RtFloat) { writeUnbounded(RiProcRunProgram, data); }

RtVoid RiProcDynamicLoad(RtPointer data, RtFloat) { writeUnbounded(RiProcDynamicLoad, data); }

RtVoid RiProcFree(RtPointer data) { std::free(data); }

}  // extern "C"
