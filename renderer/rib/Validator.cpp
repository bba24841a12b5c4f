#include "Validator.h"

#include <algorithm>

namespace ribfarm::rib {
namespace {

int basisStep(std::string_view name) {
  if (name == "bezier") return 3;
  if (name == "b-spline" || name == "bspline") return 1;
  if (name == "catmull-rom" || name == "catmullrom") return 1;
  if (name == "hermite") return 2;
  if (name == "power") return 4;
  return 0;
}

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
    case RequestId::Basis: {
      int steps[2] = {r.i(1), r.i(3)};
      for (int k = 0; k < 2; ++k) {
        if (r.isString(size_t(2 * k)) && basisStep(r.s(size_t(2 * k))) == 0)
          error(r, ErrorCode::BadToken, "unknown basis \"" + r.s(size_t(2 * k)) + "\"");
        if (steps[k] < 1) error(r, ErrorCode::Range, "basis step must be at least 1, got " + std::to_string(steps[k]));
      }
      basis_.back() = BasisSteps{std::max(steps[0], 1), std::max(steps[1], 1)};
      break;
    }
    case RequestId::ColorSamples: {
      const FloatArray& nRGB = r.fa(0);
      if (nRGB.empty() || nRGB.size() % 3 != 0 || nRGB.size() != r.fa(1).size())
        error(r, ErrorCode::Consistency, "nRGB and RGBn must both hold 3*n values");
      else
        colorComponents_ = int(nRGB.size() / 3);
      break;
    }
    default: break;
  }
  checkValues(r);
  checkParams(r);
}

void Validator::checkValues(const Request& r) {
  switch (r.id) {
    case RequestId::Format:
      if (r.i(0) < 1 || r.i(1) < 1 || r.i(0) > limits_.maxImageDimension || r.i(1) > limits_.maxImageDimension)
        error(r, r.i(0) < 1 || r.i(1) < 1 ? ErrorCode::Range : ErrorCode::Limit,
              "resolution " + std::to_string(r.i(0)) + "x" + std::to_string(r.i(1)) + " outside 1.." +
                  std::to_string(limits_.maxImageDimension));
      if (!(r.f(2) > 0)) error(r, ErrorCode::Range, "pixel aspect ratio must be positive");
      break;
    case RequestId::PixelSamples:
      if (!(r.f(0) >= 1) || !(r.f(1) >= 1) || r.f(0) > 1024 || r.f(1) > 1024)
        error(r, ErrorCode::Range, "pixel samples must be between 1 and 1024 in each direction");
      break;
    case RequestId::ShadingRate:
      if (!(r.f(0) > 0)) error(r, ErrorCode::Range, "shading rate must be positive");
      break;
    case RequestId::Sides:
      if (r.i(0) != 1 && r.i(0) != 2) error(r, ErrorCode::Range, "sides must be 1 or 2, got " + std::to_string(r.i(0)));
      break;
    case RequestId::Orientation: checkEnum(r, 0, {"outside", "inside", "lh", "rh"}, "orientation"); break;
    case RequestId::PixelFilter:
      checkEnum(r, 0, {"box", "triangle", "catmull-rom", "gaussian", "sinc", "separable-catmull-rom", "separable-gaussian", "separable-sinc", "separable-box", "separable-triangle", "blackman-harris", "mitchell", "disk", "bessel", "lanczos"}, "filter");
      if (!(r.f(1) > 0) || !(r.f(2) > 0)) error(r, ErrorCode::Range, "filter widths must be positive");
      break;
    case RequestId::Projection:
      if (!r.s(0).empty()) checkEnum(r, 0, {"perspective", "orthographic", "null"}, "projection");
      break;
    case RequestId::Clipping:
      if (!(r.f(0) > 0) || !(r.f(1) > r.f(0))) error(r, ErrorCode::Range, "clipping needs 0 < near < far");
      break;
    case RequestId::FrameAspectRatio:
      if (!(r.f(0) > 0)) error(r, ErrorCode::Range, "frame aspect ratio must be positive");
      break;
    case RequestId::CropWindow:
      if (!(r.f(0) >= 0 && r.f(0) <= r.f(1) && r.f(1) <= 1 && r.f(2) >= 0 && r.f(2) <= r.f(3) && r.f(3) <= 1))
        error(r, ErrorCode::Range, "crop window must satisfy 0 <= xmin <= xmax <= 1 and 0 <= ymin <= ymax <= 1");
      break;
    case RequestId::ShadingInterpolation: checkEnum(r, 0, {"constant", "smooth"}, "shading interpolation"); break;
    case RequestId::ErrorHandler: checkEnum(r, 0, {"ignore", "print", "abort"}, "error handler"); break;
    case RequestId::SolidBegin: checkEnum(r, 0, {"primitive", "intersection", "union", "difference"}, "solid operation"); break;
    case RequestId::GeometricApproximation:
      if (r.f(1) < 0) error(r, ErrorCode::Range, "approximation value must not be negative");
      break;
    case RequestId::MotionBegin: {
      const FloatArray& t = r.fa(0);
      if (t.empty()) error(r, ErrorCode::BadMotion, "a motion block needs at least one time");
      if (!std::is_sorted(t.begin(), t.end())) error(r, ErrorCode::BadMotion, "motion times must not decrease");
      break;
    }
    case RequestId::Procedural: {
      const std::string& kind = r.s(0);
      if (kind != "DelayedReadArchive" && kind != "RunProgram" && kind != "DynamicLoad")
        error(r, ErrorCode::BadToken, "unknown procedural \"" + kind + "\"");
      else if (r.sa(1).empty())
        error(r, ErrorCode::MissingData, kind + " needs its arguments (a file or program name)");
      break;
    }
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
      std::string what = counts ? std::string(storageClassName(p.decl.storageClass)) + " " : std::string();
      error(r, ErrorCode::Consistency,
            "parameter \"" + p.token + "\" (" + what + std::string(valueTypeName(p.decl.type)) +
                (p.decl.arraySize > 1 ? "[" + std::to_string(p.decl.arraySize) + "]" : "") + ") needs " +
                std::to_string(expected) + " values, got " + std::to_string(p.size()));
    }
  }
}

}  // namespace ribfarm::rib
