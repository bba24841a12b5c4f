#pragma once
// Procedural primitives in a RIB stream: the three standard procedurals become Procedural
// requests for the renderer to run; a subdivide function of the program's own cannot travel
// in RIB, so it is run here and its output written in its place.
#include "client/ri/ri.h"

namespace ribfarm::ri {

// RiProcedural: writes a Procedural request or expands subdivfunc in place, then calls
// freefunc.
void writeProcedural(RtPointer data, RtBound bound, RtProcSubdivFunc subdivfunc, RtProcFreeFunc freefunc);

}  // namespace ribfarm::ri
