#pragma once
// The common part of every entry point: build the request from the C arguments, size its
// parameter list for the primitive, and hand it to the current context, all under the error
// guard so that a bad call is reported instead of crashing.
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "client/ri/RiContext.h"
#include "client/ri/RiError.h"
#include "client/ri/RiParams.h"
#include "client/ri/RiSession.h"
#include "renderer/rib/Request.h"

namespace ribfarm::ri {

using Args = std::vector<rib::Arg>;

// Positional arguments from C values; they throw RiError for a NULL the request needs.
std::string text(RtToken s);
rib::FloatArray floats(const RtFloat* v, RtInt n);
rib::IntArray ints(const RtInt* v, RtInt n);
rib::StringArray strings(const RtToken* v, RtInt n);
// A 4x4 matrix as 16 floats, a basis as its standard name or its matrix, a filter function
// as its standard name (RIB can name no other).
rib::FloatArray matrix(RtFloat (*m)[4]);
rib::Arg basis(RtFloat (*m)[4]);
std::string filter(RtFilterFunc f);
// The sum of n counts (how many elements an array indexed by them holds); throws RiError for
// a negative count.
RtInt total(const RtInt* counts, RtInt n);

// Adds the parameter list (sized by the primitive's counts: `vertexCount` for Polygon and
// Points) and writes r to ctx.
void writeRequest(Context& ctx, rib::Request& r, const ParamsIn& params, std::optional<RtInt> vertexCount);

// Submits request `id` with the positional arguments that `args` returns; `args` may take the
// Context& (for its handles and color size). Returns false when the request was refused.
template <class ArgsFn>
bool submit(rib::RequestId id, ArgsFn&& args, const ParamsIn& params = {},
            std::optional<RtInt> vertexCount = std::nullopt) noexcept {
  return guarded(rib::requestName(id), false, [&] {
    Context& ctx = currentContext();
    rib::Request r;
    r.id = id;
    if constexpr (std::is_invocable_v<ArgsFn, Context&>) r.args = args(ctx);
    else r.args = args();
    writeRequest(ctx, r, params, vertexCount);
    return true;
  });
}

// A request without arguments.
inline bool submit(rib::RequestId id) noexcept {
  return submit(id, [] { return Args{}; });
}

}  // namespace ribfarm::ri
