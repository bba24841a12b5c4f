#pragma once
// The contexts RiBegin has opened in this process, the one the calls go to, and the output
// options (RiOption "rib") that the next RiBegin uses.
#include "client/ri/RiContext.h"
#include "client/ri/RiParams.h"
#include "client/ri/ri.h"

namespace ribfarm::ri {

// The current context; throws RiError(RIE_NOTSTARTED) when there is none.
Context& currentContext();
// Opens a context on `name` (see RiBegin in ri.h) and makes it current. Throws RiError.
void beginContext(RtToken name);
// Ends the current context; afterwards there is none until RiBegin or RiContext.
void endContext();
RtContextHandle currentContextHandle();
// Throws RiError(RIE_BADHANDLE) for a handle that is not an open context.
void switchContext(RtContextHandle handle);

// RiOption("rib", ...): "format" "ascii"|"binary" and "compression" "none"|"gzip" for the
// contexts opened afterwards; a value is a pointer to an RtString or to the word itself.
// Throws RiError for other names or values.
void setOutputOptions(const ParamsIn& params);

}  // namespace ribfarm::ri
