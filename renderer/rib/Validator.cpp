#include "renderer/rib/Validator.h"

#include <algorithm>

#include "renderer/rib/ArgumentViews.h"

namespace ribfarm::rib {
namespace {

bool isSubdivisionTag(std::string_view t) {
  return t == "hole" || t == "crease" || t == "corner" || t == "interpolateboundary" ||
         t == "facevaryinginterpolateboundary" || t == "facevaryingpropagatecorners" || t == "creasemethod" ||
         t == "smoothtriangles" || t == "faceedit" || t == "vertexedit" || t == "edgeedit" || t == "stitch";
}

}  // namespace

Validator::Validator(DiagnosticSink sink, ReaderLimits limits) : sink_(std::move(sink)), limits_(limits) {}

void Validator::error(const Request& r, ErrorCode code, std::string message) {
  Diagnostic d;
  d.code = code;
  d.severity = Severity::Error;
  d.where = r.where;
  d.request = std::string(r.name());
  d.message = std::move(message);
  ++errors_;
  if (sink_) sink_(d);
}

void Validator::checkValue(const Request& r, const ValueSet& set) {
  if (set.slot >= r.args.size()) return;  // the short form of a request without it
  const std::string& v = std::get<std::string>(r.args[set.slot]);
  if (v.empty() && set.emptyAllowed) return;
  if (std::find(set.values.begin(), set.values.end(), v) != set.values.end()) return;
  std::string list;
  for (auto a : set.values) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
  error(r, ErrorCode::BadToken, std::string(set.what) + " \"" + v + "\" is not one of " + list);
}

void Validator::request(const Request& r) {
  switch (r.id) {
    case RequestId::AttributeBegin: basis_.push_back(basis_.back()); break;
    case RequestId::AttributeEnd:
      if (basis_.size() > 1) basis_.pop_back();
      break;
    case RequestId::Basis: {
      // Only tracked here: the graphics state reports bad basis names and steps.
      const auto basis = r.arg<BasisArgs>();
      basis_.back() = BasisSteps{std::max(basis.ustep(), 1), std::max(basis.vstep(), 1)};
      break;
    }
    case RequestId::ColorSamples: {
      const auto samples = r.arg<ColorSamplesArgs>();
      const size_t n = samples.nRGB().size();
      if (n != 0 && n % 3 == 0 && n == samples.RGBn().size()) colorComponents_ = int(n / 3);
      break;
    }
    default: break;
  }
  checkValues(r);
  checkParams(r);
}

void Validator::checkValues(const Request& r) {
  for (const ValueSet& set : valueSets(r.id)) checkValue(r, set);
  switch (r.id) {
    case RequestId::PixelFilter: {
      const auto filter = r.arg<PixelFilterArgs>();
      if (!(filter.xwidth() > 0) || !(filter.ywidth() > 0)) error(r, ErrorCode::Range, "filter widths must be positive");
      break;
    }
    case RequestId::GeometricApproximation:
      if (r.arg<GeometricApproximationArgs>().value() < 0) error(r, ErrorCode::Range, "approximation value must not be negative");
      break;
    case RequestId::SubdivisionMesh: checkSubdivisionTags(r); break;
    case RequestId::TrimCurve: {
      const auto trim = r.arg<TrimCurveArgs>();
      const IntArray &ncurves = trim.ncurves(), &order = trim.order(), &n = trim.n();
      size_t curves = 0;
      for (int32_t c : ncurves) curves += size_t(std::max(c, 0));
      if (order.size() != curves || n.size() != curves || trim.min().size() != curves || trim.max().size() != curves)
        error(r, ErrorCode::Consistency, "order, min, max and n need one value per curve (" + std::to_string(curves) + ")");
      break;
    }
    default: break;
  }
}

void Validator::checkSubdivisionTags(const Request& r) {
  const auto mesh = r.arg<SubdivisionMeshArgs>();
  if (!mesh.full()) return;  // the short form without tags
  const StringArray& tags = mesh.tags();
  const IntArray& nargs = mesh.nargs();
  if (nargs.size() != 2 * tags.size()) {
    error(r, ErrorCode::Consistency, "nargs needs 2 values per tag (" + std::to_string(2 * tags.size()) + "), got " + std::to_string(nargs.size()));
    return;
  }
  size_t ints = 0, floats = 0;
  for (size_t k = 0; k < tags.size(); ++k) {
    if (!isSubdivisionTag(tags[k])) error(r, ErrorCode::BadToken, "unknown subdivision tag \"" + tags[k] + "\"");
    ints += size_t(std::max(nargs[2 * k], 0));
    floats += size_t(std::max(nargs[2 * k + 1], 0));
  }
  const size_t givenInts = mesh.intargs().size(), givenFloats = mesh.floatargs().size();
  if (ints != givenInts || floats != givenFloats)
    error(r, ErrorCode::Consistency, "tags need " + std::to_string(ints) + " integer and " + std::to_string(floats) + " float arguments, got " + std::to_string(givenInts) + " and " + std::to_string(givenFloats));
}

void Validator::checkParams(const Request& r) {
  if (r.params.empty() && !isPrimitive(r.id)) return;
  std::optional<PrimitiveCounts> counts;
  if (isPrimitive(r.id)) {
    std::string why;
    counts = primitiveCounts(r, basis_.back(), &why);
    if (!counts) {
      error(r, ErrorCode::Consistency, why);
      return;
    }
    // Quadrics have their shape in their arguments, blobs in their code.
    const PrimitiveFamily family = primitiveFamily(r.id);
    bool needsP = family != PrimitiveFamily::Quadric && family != PrimitiveFamily::Blobby;
    if (needsP && !r.param("P") && !r.param("Pw") && !(r.param("Pz") && family == PrimitiveFamily::Patch))
      error(r, ErrorCode::MissingData, "no \"P\" (or \"Pw\") positions given");
  }
  for (const Parameter& p : r.params) {
    if (!p.declared) continue;  // already reported by the reader
    size_t expected = counts ? expectedValueCount(p.decl, *counts, colorComponents_)
                             : size_t(p.decl.componentsPerElement(colorComponents_));
    if (p.size() != expected) {
      std::string type = counts ? declarationText(p.decl) : typeText(p.decl);
      error(r, ErrorCode::Consistency,
            "parameter \"" + p.token + "\" (" + type + ") needs " + std::to_string(expected) + " values, got " +
                std::to_string(p.size()));
    }
  }
}

}  // namespace ribfarm::rib
