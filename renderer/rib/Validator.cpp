#include "Validator.h"

#include <algorithm>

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

void Validator::checkEnum(const Request& r, size_t arg, std::initializer_list<std::string_view> allowed,
                          std::string_view what) {
  const std::string& v = r.s(arg);
  if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return;
  std::string list;
  for (auto a : allowed) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
  error(r, ErrorCode::BadToken, std::string(what) + " \"" + v + "\" is not one of " + list);
}

void Validator::request(const Request& r) {
  switch (r.id) {
    case RequestId::AttributeBegin: basis_.push_back(basis_.back()); break;
    case RequestId::AttributeEnd:
      if (basis_.size() > 1) basis_.pop_back();
      break;
    case RequestId::Basis:
      // Only tracked here: the graphics state reports bad basis names and steps.
      basis_.back() = BasisSteps{std::max(r.i(1), 1), std::max(r.i(3), 1)};
      break;
    case RequestId::ColorSamples:
      if (!r.fa(0).empty() && r.fa(0).size() % 3 == 0 && r.fa(0).size() == r.fa(1).size())
        colorComponents_ = int(r.fa(0).size() / 3);
      break;
    default: break;
  }
  checkValues(r);
  checkParams(r);
}

void Validator::checkValues(const Request& r) {
  switch (r.id) {
    case RequestId::PixelFilter:
      checkEnum(r, 0, {"box", "triangle", "catmull-rom", "gaussian", "sinc", "separable-catmull-rom", "separable-gaussian", "separable-sinc", "separable-box", "separable-triangle", "blackman-harris", "mitchell", "disk", "bessel", "lanczos"}, "filter");
      if (!(r.f(1) > 0) || !(r.f(2) > 0)) error(r, ErrorCode::Range, "filter widths must be positive");
      break;
    case RequestId::Projection:
      if (!r.s(0).empty()) checkEnum(r, 0, {"perspective", "orthographic", "null"}, "projection");
      break;
    case RequestId::GeometricApproximation:
      if (r.f(1) < 0) error(r, ErrorCode::Range, "approximation value must not be negative");
      break;
    case RequestId::SubdivisionMesh: checkSubdivisionTags(r); break;
    case RequestId::TrimCurve: {
      const IntArray &ncurves = r.ia(0), &order = r.ia(1), &n = r.ia(5);
      size_t curves = 0;
      for (int32_t c : ncurves) curves += size_t(std::max(c, 0));
      if (order.size() != curves || n.size() != curves || r.fa(3).size() != curves || r.fa(4).size() != curves)
        error(r, ErrorCode::Consistency, "order, min, max and n need one value per curve (" + std::to_string(curves) + ")");
      break;
    }
    default: break;
  }
}

void Validator::checkSubdivisionTags(const Request& r) {
  if (r.args.size() < 7) return;  // the short form without tags
  const StringArray& tags = r.sa(3);
  const IntArray& nargs = r.ia(4);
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
  if (ints != r.ia(5).size() || floats != r.fa(6).size())
    error(r, ErrorCode::Consistency, "tags need " + std::to_string(ints) + " integer and " + std::to_string(floats) + " float arguments, got " + std::to_string(r.ia(5).size()) + " and " + std::to_string(r.fa(6).size()));
  if (r.s(0) != "catmull-clark" && r.s(0) != "loop" && r.s(0) != "bilinear")
    error(r, ErrorCode::BadToken, "unknown subdivision scheme \"" + r.s(0) + "\"");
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
    bool needsP = r.id != RequestId::Blobby && r.id != RequestId::Sphere && r.id != RequestId::Cone &&
                  r.id != RequestId::Cylinder && r.id != RequestId::Hyperboloid && r.id != RequestId::Paraboloid &&
                  r.id != RequestId::Disk && r.id != RequestId::Torus;
    if (needsP && !r.param("P") && !r.param("Pw") && !(r.param("Pz") && (r.id == RequestId::Patch || r.id == RequestId::PatchMesh)))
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
