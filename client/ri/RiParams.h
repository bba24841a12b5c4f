#pragma once
// Parameter lists: the (token, value pointer) pairs of the C API, turned into typed RIB
// parameters. A value pointer carries no length, so each token is resolved to its declaration
// and the primitive's counts give the number of values to copy.
#include <cstdarg>
#include <string_view>
#include <vector>

#include "client/ri/ri.h"
#include "renderer/rib/Declaration.h"
#include "renderer/rib/PrimitiveCounts.h"
#include "renderer/rib/Request.h"

namespace ribfarm::ri {

// A parameter list as a ...V function receives it.
struct ParamsIn {
  RtInt n = 0;
  RtToken* tokens = nullptr;
  RtPointer* values = nullptr;
};

// The RI_NULL-terminated (token, value) pairs of a vararg call, held for its ...V form.
class VarArgParams {
 public:
  // Never throws (it runs outside the error guard): when out of memory it reports RIE_NOMEM
  // and holds a negative count, which the ...V form refuses.
  VarArgParams(va_list args, std::string_view function) noexcept;
  RtInt count() const { return count_; }
  RtToken* tokens() { return tokens_.data(); }
  RtPointer* values() { return values_.data(); }

 private:
  std::vector<RtToken> tokens_;
  std::vector<RtPointer> values_;
  RtInt count_ = 0;
};

// The typed parameters, each with the number of values its declaration takes for `counts`.
// Unknown or malformed tokens and missing values are reported for `function` and skipped;
// a negative count or missing arrays throw RiError.
rib::ParamList convertParams(std::string_view function, const ParamsIn& in, const rib::DeclarationTable& declarations,
                             const rib::PrimitiveCounts& counts, int colorComponents);

}  // namespace ribfarm::ri

// In a vararg entry point RiNAME: collects the pairs after parameter `last` into `params`
// (errors are reported for NAME, the function's name without "Ri").
#define RI_COLLECT_PARAMS(last)                                                       \
  va_list varargs_;                                                                   \
  va_start(varargs_, last);                                                           \
  ::ribfarm::ri::VarArgParams params(varargs_, std::string_view(__func__).substr(2)); \
  va_end(varargs_)
// The collected pairs as the ...V form's (n, tokens, values) arguments.
#define RI_PARAMS params.count(), params.tokens(), params.values()
