#include "client/ri/RiCall.h"

#include "client/ri/RiBasis.h"
#include "client/ri/RiFilters.h"

namespace ribfarm::ri {
namespace {

void requireArray(const void* v, RtInt n) {
  if (n < 0) throw RiError(RIE_RANGE, RIE_ERROR, "negative array length " + std::to_string(n));
  if (n > 0 && !v) throw RiError(RIE_MISSINGDATA, RIE_ERROR, "NULL instead of an array of " + std::to_string(n));
}

}  // namespace

std::string text(RtToken s) {
  if (!s) throw RiError(RIE_MISSINGDATA, RIE_ERROR, "NULL instead of a string");
  return s;
}

rib::FloatArray floats(const RtFloat* v, RtInt n) {
  requireArray(v, n);
  return rib::FloatArray(v, v + n);
}

rib::IntArray ints(const RtInt* v, RtInt n) {
  requireArray(v, n);
  return rib::IntArray(v, v + n);
}

rib::StringArray strings(const RtToken* v, RtInt n) {
  requireArray(v, n);
  rib::StringArray out;
  for (RtInt k = 0; k < n; ++k) out.push_back(text(v[k]));
  return out;
}

rib::FloatArray matrix(RtFloat (*m)[4]) {
  if (!m) throw RiError(RIE_MISSINGDATA, RIE_ERROR, "NULL instead of a matrix");
  return floats(&m[0][0], 16);
}

rib::Arg basis(RtFloat (*m)[4]) {
  if (!m) throw RiError(RIE_MISSINGDATA, RIE_ERROR, "NULL instead of a basis matrix");
  if (auto name = standardBasisName(m)) return std::string(*name);
  return matrix(m);
}

std::string filter(RtFilterFunc f) {
  auto name = standardFilterName(f);
  if (!name) throw RiError(RIE_INCAPABLE, RIE_ERROR, "only the standard filter functions (RiGaussianFilter ...) can be written to RIB");
  return std::string(*name);
}

RtInt total(const RtInt* counts, RtInt n) {
  requireArray(counts, n);
  int64_t sum = 0;
  for (RtInt k = 0; k < n; ++k) {
    if (counts[k] < 0) throw RiError(RIE_RANGE, RIE_ERROR, "negative count " + std::to_string(counts[k]));
    sum += counts[k];
  }
  if (sum > INT32_MAX) throw RiError(RIE_LIMIT, RIE_ERROR, "counts add up to more than 2^31");
  return RtInt(sum);
}

void writeRequest(Context& ctx, rib::Request& r, const ParamsIn& params, std::optional<RtInt> vertexCount) {
  rib::PrimitiveCounts counts;  // one value per variable outside primitives
  if (rib::isPrimitive(r.id)) {
    if (vertexCount && *vertexCount < 0) throw RiError(RIE_RANGE, RIE_ERROR, "negative vertex count " + std::to_string(*vertexCount));
    std::string why;
    auto c = rib::primitiveCounts(r, ctx.basisSteps(), &why, vertexCount ? std::optional<size_t>(*vertexCount) : std::nullopt);
    if (!c) throw RiError(RIE_CONSISTENCY, RIE_ERROR, why);
    counts = *c;
  }
  r.params = convertParams(rib::requestName(r.id), params, ctx.declarations(), counts, ctx.colorComponents());
  ctx.write(r);
}

}  // namespace ribfarm::ri
