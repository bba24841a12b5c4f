// The C entry points. Each builds its request's positional arguments and hands them, with
// its parameter list, to submit() (RiCall.h); vararg forms collect their pairs and call the
// ...V form.
#include <cstdarg>
#include <cstdio>
#include <string>
#include <unordered_set>
#include <vector>

#include "RiBasis.h"
#include "RiCall.h"
#include "RiFilters.h"
#include "RiProcedurals.h"
#include "ri.h"

// RISpec puts a float parameter before "..." (RiSphere, RiCone): va_start on it is fine on
// every ABI this builds for, but clang warns about the promotion.
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wvarargs"
#endif

namespace ribfarm::ri {
namespace {

using rib::RequestId;

// A request whose only positional argument is a name: "Surface name params".
void named(RequestId id, RtToken name, const ParamsIn& params) {
  submit(id, [&] { return Args{text(name)}; }, params);
}

RtLightHandle lightSource(RequestId id, RtToken name, const ParamsIn& params) {
  int32_t handle = 0;
  bool written = submit(id, [&](Context& c) {
    handle = c.newLight();
    return Args{text(name), handle};
  }, params);
  return written ? handleFromNumber(handle) : nullptr;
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

// "Name params" requests: the V form and the vararg form.
#define RI_NAMED_REQUEST(Name)                                                           \
  RtVoid Ri##Name##V(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]) {      \
    named(RequestId::Name, name, {n, tokens, values});                                   \
  }                                                                                      \
  RtVoid Ri##Name(RtToken name, ...) {                                                   \
    RI_COLLECT_PARAMS(name);                                                             \
    Ri##Name##V(name, RI_PARAMS);                                                        \
  }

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

// ---- frames and options -----------------------------------------------------------------

RtVoid RiFrameBegin(RtInt frame) {
  submit(RequestId::FrameBegin, [&] { return Args{frame}; });
}
RtVoid RiFrameEnd(void) { submit(RequestId::FrameEnd); }
RtVoid RiWorldBegin(void) { submit(RequestId::WorldBegin); }
RtVoid RiWorldEnd(void) { submit(RequestId::WorldEnd); }

RtVoid RiFormat(RtInt xresolution, RtInt yresolution, RtFloat pixelaspectratio) {
  submit(RequestId::Format, [&] { return Args{xresolution, yresolution, pixelaspectratio}; });
}
RtVoid RiFrameAspectRatio(RtFloat frameaspectratio) {
  submit(RequestId::FrameAspectRatio, [&] { return Args{frameaspectratio}; });
}
RtVoid RiScreenWindow(RtFloat left, RtFloat right, RtFloat bottom, RtFloat top) {
  submit(RequestId::ScreenWindow, [&] { return Args{left, right, bottom, top}; });
}
RtVoid RiCropWindow(RtFloat xmin, RtFloat xmax, RtFloat ymin, RtFloat ymax) {
  submit(RequestId::CropWindow, [&] { return Args{xmin, xmax, ymin, ymax}; });
}
RI_NAMED_REQUEST(Projection)
RtVoid RiClipping(RtFloat hither, RtFloat yon) {
  submit(RequestId::Clipping, [&] { return Args{hither, yon}; });
}
RtVoid RiClippingPlane(RtFloat x, RtFloat y, RtFloat z, RtFloat nx, RtFloat ny, RtFloat nz) {
  submit(RequestId::ClippingPlane, [&] { return Args{x, y, z, nx, ny, nz}; });
}
RtVoid RiDepthOfField(RtFloat fstop, RtFloat focallength, RtFloat focaldistance) {
  submit(RequestId::DepthOfField, [&] { return Args{fstop, focallength, focaldistance}; });
}
RtVoid RiShutter(RtFloat opentime, RtFloat closetime) {
  submit(RequestId::Shutter, [&] { return Args{opentime, closetime}; });
}
RtVoid RiPixelVariance(RtFloat variation) {
  submit(RequestId::PixelVariance, [&] { return Args{variation}; });
}
RtVoid RiPixelSamples(RtFloat xsamples, RtFloat ysamples) {
  submit(RequestId::PixelSamples, [&] { return Args{xsamples, ysamples}; });
}
RtVoid RiPixelFilter(RtFilterFunc filterfunc, RtFloat xwidth, RtFloat ywidth) {
  submit(RequestId::PixelFilter, [&] { return Args{filter(filterfunc), xwidth, ywidth}; });
}
RtVoid RiExposure(RtFloat gain, RtFloat gamma) {
  submit(RequestId::Exposure, [&] { return Args{gain, gamma}; });
}
RI_NAMED_REQUEST(Imager)
RtVoid RiQuantize(RtToken type, RtInt one, RtInt min, RtInt max, RtFloat ditheramplitude) {
  submit(RequestId::Quantize, [&] { return Args{text(type), one, min, max, ditheramplitude}; });
}
RtVoid RiDisplayV(RtString name, RtToken type, RtToken mode, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::Display, [&] { return Args{text(name), text(type), text(mode)}; }, {n, tokens, values});
}
RtVoid RiDisplay(RtString name, RtToken type, RtToken mode, ...) {
  RI_COLLECT_PARAMS(mode);
  RiDisplayV(name, type, mode, RI_PARAMS);
}
RI_NAMED_REQUEST(DisplayChannel)
RI_NAMED_REQUEST(Hider)
RtVoid RiColorSamples(RtInt n, RtFloat nRGB[], RtFloat RGBn[]) {
  submit(RequestId::ColorSamples, [&] {
    if (n < 1) throw RiError(RIE_RANGE, RIE_ERROR, "needs at least one color sample, got " + std::to_string(n));
    return Args{floats(nRGB, 3 * n), floats(RGBn, 3 * n)};
  });
}
RtVoid RiRelativeDetail(RtFloat relativedetail) {
  submit(RequestId::RelativeDetail, [&] { return Args{relativedetail}; });
}
RtVoid RiOptionV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]) {
  // Option "rib" is for this library (the output encoding), not for the renderer.
  if (name && std::string_view(name) == "rib") guarded("Option", [&] { setOutputOptions({n, tokens, values}); });
  else named(RequestId::Option, name, {n, tokens, values});
}
RtVoid RiOption(RtToken name, ...) {
  RI_COLLECT_PARAMS(name);
  RiOptionV(name, RI_PARAMS);
}
RI_NAMED_REQUEST(Camera)

// ---- attributes -------------------------------------------------------------------------

RtVoid RiAttributeBegin(void) { submit(RequestId::AttributeBegin); }
RtVoid RiAttributeEnd(void) { submit(RequestId::AttributeEnd); }
RtVoid RiColor(RtColor color) {
  submit(RequestId::Color, [&](Context& c) { return Args{floats(color, c.colorComponents())}; });
}
RtVoid RiOpacity(RtColor color) {
  submit(RequestId::Opacity, [&](Context& c) { return Args{floats(color, c.colorComponents())}; });
}
RtVoid RiTextureCoordinates(RtFloat s1, RtFloat t1, RtFloat s2, RtFloat t2, RtFloat s3, RtFloat t3, RtFloat s4,
                            RtFloat t4) {
  submit(RequestId::TextureCoordinates, [&] { return Args{ribfarm::rib::FloatArray{s1, t1, s2, t2, s3, t3, s4, t4}}; });
}
RtLightHandle RiLightSourceV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]) {
  return lightSource(RequestId::LightSource, name, {n, tokens, values});
}
RtLightHandle RiLightSource(RtToken name, ...) {
  RI_COLLECT_PARAMS(name);
  return RiLightSourceV(name, RI_PARAMS);
}
RtLightHandle RiAreaLightSourceV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]) {
  return lightSource(RequestId::AreaLightSource, name, {n, tokens, values});
}
RtLightHandle RiAreaLightSource(RtToken name, ...) {
  RI_COLLECT_PARAMS(name);
  return RiAreaLightSourceV(name, RI_PARAMS);
}
RtVoid RiIlluminate(RtLightHandle light, RtBoolean onoff) {
  submit(RequestId::Illuminate, [&](Context& c) { return Args{c.light(light), RtInt(onoff)}; });
}
RI_NAMED_REQUEST(Surface)
RI_NAMED_REQUEST(Displacement)
RI_NAMED_REQUEST(Atmosphere)
RI_NAMED_REQUEST(Interior)
RI_NAMED_REQUEST(Exterior)
RtVoid RiShadingRate(RtFloat size) {
  submit(RequestId::ShadingRate, [&] { return Args{size}; });
}
RtVoid RiShadingInterpolation(RtToken type) {
  submit(RequestId::ShadingInterpolation, [&] { return Args{text(type)}; });
}
RtVoid RiMatte(RtBoolean onoff) {
  submit(RequestId::Matte, [&] { return Args{RtInt(onoff)}; });
}
RtVoid RiBound(RtBound bound) {
  submit(RequestId::Bound, [&] { return Args{floats(bound, 6)}; });
}
RtVoid RiDetail(RtBound bound) {
  submit(RequestId::Detail, [&] { return Args{floats(bound, 6)}; });
}
RtVoid RiDetailRange(RtFloat minvisible, RtFloat lowertransition, RtFloat uppertransition, RtFloat maxvisible) {
  submit(RequestId::DetailRange,
         [&] { return Args{ribfarm::rib::FloatArray{minvisible, lowertransition, uppertransition, maxvisible}}; });
}
RtVoid RiGeometricApproximation(RtToken type, RtFloat value) {
  submit(RequestId::GeometricApproximation, [&] { return Args{text(type), value}; });
}
RtVoid RiOrientation(RtToken orientation) {
  submit(RequestId::Orientation, [&] { return Args{text(orientation)}; });
}
RtVoid RiReverseOrientation(void) { submit(RequestId::ReverseOrientation); }
RtVoid RiSides(RtInt nsides) {
  submit(RequestId::Sides, [&] { return Args{nsides}; });
}
RI_NAMED_REQUEST(Attribute)

// ---- transformations --------------------------------------------------------------------

RtVoid RiIdentity(void) { submit(RequestId::Identity); }
RtVoid RiTransform(RtMatrix transform) {
  submit(RequestId::Transform, [&] { return Args{matrix(transform)}; });
}
RtVoid RiConcatTransform(RtMatrix transform) {
  submit(RequestId::ConcatTransform, [&] { return Args{matrix(transform)}; });
}
RtVoid RiPerspective(RtFloat fov) {
  submit(RequestId::Perspective, [&] { return Args{fov}; });
}
RtVoid RiTranslate(RtFloat dx, RtFloat dy, RtFloat dz) {
  submit(RequestId::Translate, [&] { return Args{dx, dy, dz}; });
}
RtVoid RiRotate(RtFloat angle, RtFloat dx, RtFloat dy, RtFloat dz) {
  submit(RequestId::Rotate, [&] { return Args{angle, dx, dy, dz}; });
}
RtVoid RiScale(RtFloat sx, RtFloat sy, RtFloat sz) {
  submit(RequestId::Scale, [&] { return Args{sx, sy, sz}; });
}
RtVoid RiSkew(RtFloat angle, RtFloat dx1, RtFloat dy1, RtFloat dz1, RtFloat dx2, RtFloat dy2, RtFloat dz2) {
  submit(RequestId::Skew, [&] { return Args{ribfarm::rib::FloatArray{angle, dx1, dy1, dz1, dx2, dy2, dz2}}; });
}
RI_NAMED_REQUEST(Deformation)
RtVoid RiCoordinateSystem(RtToken space) {
  submit(RequestId::CoordinateSystem, [&] { return Args{text(space)}; });
}
RtVoid RiScopedCoordinateSystem(RtToken space) {
  submit(RequestId::ScopedCoordinateSystem, [&] { return Args{text(space)}; });
}
RtVoid RiCoordSysTransform(RtToken space) {
  submit(RequestId::CoordSysTransform, [&] { return Args{text(space)}; });
}
RtPoint* RiTransformPoints(RtToken, RtToken, RtInt, RtPoint[]) {
  return guarded("TransformPoints", static_cast<RtPoint*>(nullptr), []() -> RtPoint* {
    currentContext();
    throw RiError(RIE_INCAPABLE, RIE_WARNING, "a RIB stream cannot transform points between coordinate systems");
  });
}
RtVoid RiTransformBegin(void) { submit(RequestId::TransformBegin); }
RtVoid RiTransformEnd(void) { submit(RequestId::TransformEnd); }

// ---- geometric primitives ---------------------------------------------------------------

RtVoid RiPolygonV(RtInt nvertices, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::Polygon, [] { return Args{}; }, {n, tokens, values}, nvertices);
}
RtVoid RiPolygon(RtInt nvertices, ...) {
  RI_COLLECT_PARAMS(nvertices);
  RiPolygonV(nvertices, RI_PARAMS);
}
RtVoid RiGeneralPolygonV(RtInt nloops, RtInt nvertices[], RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::GeneralPolygon, [&] { return Args{ints(nvertices, nloops)}; }, {n, tokens, values});
}
RtVoid RiGeneralPolygon(RtInt nloops, RtInt nvertices[], ...) {
  RI_COLLECT_PARAMS(nvertices);
  RiGeneralPolygonV(nloops, nvertices, RI_PARAMS);
}
RtVoid RiPointsPolygonsV(RtInt npolys, RtInt nvertices[], RtInt vertices[], RtInt n, RtToken tokens[],
                         RtPointer values[]) {
  submit(RequestId::PointsPolygons, [&] {
    return Args{ints(nvertices, npolys), ints(vertices, total(nvertices, npolys))};
  }, {n, tokens, values});
}
RtVoid RiPointsPolygons(RtInt npolys, RtInt nvertices[], RtInt vertices[], ...) {
  RI_COLLECT_PARAMS(vertices);
  RiPointsPolygonsV(npolys, nvertices, vertices, RI_PARAMS);
}
RtVoid RiPointsGeneralPolygonsV(RtInt npolys, RtInt nloops[], RtInt nvertices[], RtInt vertices[], RtInt n,
                                RtToken tokens[], RtPointer values[]) {
  submit(RequestId::PointsGeneralPolygons, [&] {
    RtInt loops = total(nloops, npolys);
    return Args{ints(nloops, npolys), ints(nvertices, loops), ints(vertices, total(nvertices, loops))};
  }, {n, tokens, values});
}
RtVoid RiPointsGeneralPolygons(RtInt npolys, RtInt nloops[], RtInt nvertices[], RtInt vertices[], ...) {
  RI_COLLECT_PARAMS(vertices);
  RiPointsGeneralPolygonsV(npolys, nloops, nvertices, vertices, RI_PARAMS);
}
RtVoid RiBasis(RtBasis ubasis, RtInt ustep, RtBasis vbasis, RtInt vstep) {
  submit(RequestId::Basis, [&] { return Args{basis(ubasis), ustep, basis(vbasis), vstep}; });
}
RI_NAMED_REQUEST(Patch)
RtVoid RiPatchMeshV(RtToken type, RtInt nu, RtToken uwrap, RtInt nv, RtToken vwrap, RtInt n, RtToken tokens[],
                    RtPointer values[]) {
  submit(RequestId::PatchMesh, [&] { return Args{text(type), nu, text(uwrap), nv, text(vwrap)}; }, {n, tokens, values});
}
RtVoid RiPatchMesh(RtToken type, RtInt nu, RtToken uwrap, RtInt nv, RtToken vwrap, ...) {
  RI_COLLECT_PARAMS(vwrap);
  RiPatchMeshV(type, nu, uwrap, nv, vwrap, RI_PARAMS);
}
RtVoid RiNuPatchV(RtInt nu, RtInt uorder, RtFloat uknot[], RtFloat umin, RtFloat umax, RtInt nv, RtInt vorder,
                  RtFloat vknot[], RtFloat vmin, RtFloat vmax, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::NuPatch, [&] {
    return Args{nu, uorder, floats(uknot, nu + uorder), umin, umax, nv, vorder, floats(vknot, nv + vorder), vmin, vmax};
  }, {n, tokens, values});
}
RtVoid RiNuPatch(RtInt nu, RtInt uorder, RtFloat uknot[], RtFloat umin, RtFloat umax, RtInt nv, RtInt vorder,
                 RtFloat vknot[], RtFloat vmin, RtFloat vmax, ...) {
  RI_COLLECT_PARAMS(vmax);
  RiNuPatchV(nu, uorder, uknot, umin, umax, nv, vorder, vknot, vmin, vmax, RI_PARAMS);
}
RtVoid RiTrimCurve(RtInt nloops, RtInt ncurves[], RtInt order[], RtFloat knot[], RtFloat min[], RtFloat max[],
                   RtInt n[], RtFloat u[], RtFloat v[], RtFloat w[]) {
  submit(RequestId::TrimCurve, [&] {
    RtInt curves = total(ncurves, nloops);
    RtInt points = total(n, curves);
    RtInt knots = total(order, curves) + points;  // n[i] + order[i] per curve
    return Args{ints(ncurves, nloops), ints(order, curves), floats(knot, knots), floats(min, curves),
                floats(max, curves), ints(n, curves), floats(u, points), floats(v, points), floats(w, points)};
  });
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
RtVoid RiSphereV(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n, RtToken tokens[],
                 RtPointer values[]) {
  submit(RequestId::Sphere, [&] { return Args{radius, zmin, zmax, thetamax}; }, {n, tokens, values});
}
RtVoid RiSphere(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...) {
  RI_COLLECT_PARAMS(thetamax);
  RiSphereV(radius, zmin, zmax, thetamax, RI_PARAMS);
}
RtVoid RiConeV(RtFloat height, RtFloat radius, RtFloat thetamax, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::Cone, [&] { return Args{height, radius, thetamax}; }, {n, tokens, values});
}
RtVoid RiCone(RtFloat height, RtFloat radius, RtFloat thetamax, ...) {
  RI_COLLECT_PARAMS(thetamax);
  RiConeV(height, radius, thetamax, RI_PARAMS);
}
RtVoid RiCylinderV(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n, RtToken tokens[],
                   RtPointer values[]) {
  submit(RequestId::Cylinder, [&] { return Args{radius, zmin, zmax, thetamax}; }, {n, tokens, values});
}
RtVoid RiCylinder(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...) {
  RI_COLLECT_PARAMS(thetamax);
  RiCylinderV(radius, zmin, zmax, thetamax, RI_PARAMS);
}
RtVoid RiHyperboloidV(RtPoint point1, RtPoint point2, RtFloat thetamax, RtInt n, RtToken tokens[],
                      RtPointer values[]) {
  submit(RequestId::Hyperboloid, [&] { return Args{floats(point1, 3), floats(point2, 3), thetamax}; },
         {n, tokens, values});
}
RtVoid RiHyperboloid(RtPoint point1, RtPoint point2, RtFloat thetamax, ...) {
  RI_COLLECT_PARAMS(thetamax);
  RiHyperboloidV(point1, point2, thetamax, RI_PARAMS);
}
RtVoid RiParaboloidV(RtFloat rmax, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n, RtToken tokens[],
                     RtPointer values[]) {
  submit(RequestId::Paraboloid, [&] { return Args{rmax, zmin, zmax, thetamax}; }, {n, tokens, values});
}
RtVoid RiParaboloid(RtFloat rmax, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...) {
  RI_COLLECT_PARAMS(thetamax);
  RiParaboloidV(rmax, zmin, zmax, thetamax, RI_PARAMS);
}
RtVoid RiDiskV(RtFloat height, RtFloat radius, RtFloat thetamax, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::Disk, [&] { return Args{height, radius, thetamax}; }, {n, tokens, values});
}
RtVoid RiDisk(RtFloat height, RtFloat radius, RtFloat thetamax, ...) {
  RI_COLLECT_PARAMS(thetamax);
  RiDiskV(height, radius, thetamax, RI_PARAMS);
}
RtVoid RiTorusV(RtFloat majorradius, RtFloat minorradius, RtFloat phimin, RtFloat phimax, RtFloat thetamax, RtInt n,
                RtToken tokens[], RtPointer values[]) {
  submit(RequestId::Torus, [&] { return Args{majorradius, minorradius, phimin, phimax, thetamax}; },
         {n, tokens, values});
}
RtVoid RiTorus(RtFloat majorradius, RtFloat minorradius, RtFloat phimin, RtFloat phimax, RtFloat thetamax, ...) {
  RI_COLLECT_PARAMS(thetamax);
  RiTorusV(majorradius, minorradius, phimin, phimax, thetamax, RI_PARAMS);
}
RtVoid RiPointsV(RtInt npoints, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::Points, [] { return Args{}; }, {n, tokens, values}, npoints);
}
RtVoid RiPoints(RtInt npoints, ...) {
  RI_COLLECT_PARAMS(npoints);
  RiPointsV(npoints, RI_PARAMS);
}
RtVoid RiCurvesV(RtToken type, RtInt ncurves, RtInt nvertices[], RtToken wrap, RtInt n, RtToken tokens[],
                 RtPointer values[]) {
  submit(RequestId::Curves, [&] { return Args{text(type), ints(nvertices, ncurves), text(wrap)}; },
         {n, tokens, values});
}
RtVoid RiCurves(RtToken type, RtInt ncurves, RtInt nvertices[], RtToken wrap, ...) {
  RI_COLLECT_PARAMS(wrap);
  RiCurvesV(type, ncurves, nvertices, wrap, RI_PARAMS);
}
RtVoid RiBlobbyV(RtInt nleaf, RtInt ncode, RtInt code[], RtInt nflt, RtFloat flt[], RtInt nstr, RtToken str[],
                 RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::Blobby, [&] { return Args{nleaf, ints(code, ncode), floats(flt, nflt), strings(str, nstr)}; },
         {n, tokens, values});
}
RtVoid RiBlobby(RtInt nleaf, RtInt ncode, RtInt code[], RtInt nflt, RtFloat flt[], RtInt nstr, RtToken str[],
                ...) {
  RI_COLLECT_PARAMS(str);
  RiBlobbyV(nleaf, ncode, code, nflt, flt, nstr, str, RI_PARAMS);
}
RtVoid RiProcedural(RtPointer data, RtBound bound, RtProcSubdivFunc subdivfunc, RtProcFreeFunc freefunc) {
  writeProcedural(data, bound, subdivfunc, freefunc);
}
RI_NAMED_REQUEST(Geometry)

RtVoid RiSolidBegin(RtToken operation) {
  submit(RequestId::SolidBegin, [&] { return Args{text(operation)}; });
}
RtVoid RiSolidEnd(void) { submit(RequestId::SolidEnd); }
RtObjectHandle RiObjectBegin(void) {
  int32_t handle = 0;
  bool written = submit(RequestId::ObjectBegin, [&](Context& c) {
    handle = c.newObject();
    return Args{handle};
  });
  return written ? handleFromNumber(handle) : nullptr;
}
RtVoid RiObjectEnd(void) { submit(RequestId::ObjectEnd); }
RtVoid RiObjectInstance(RtObjectHandle handle) {
  submit(RequestId::ObjectInstance, [&](Context& c) { return Args{c.object(handle)}; });
}

// ---- motion -----------------------------------------------------------------------------

RtVoid RiMotionBeginV(RtInt n, RtFloat times[]) {
  submit(RequestId::MotionBegin, [&] { return Args{floats(times, n)}; });
}
RtVoid RiMotionBegin(RtInt n, ...) {
  va_list args;
  va_start(args, n);
  guarded("MotionBegin", [&] {
    std::vector<RtFloat> times;
    for (RtInt k = 0; k < n; ++k) times.push_back(RtFloat(va_arg(args, double)));  // floats arrive as doubles
    RiMotionBeginV(n, times.data());
  });
  va_end(args);
}
RtVoid RiMotionEnd(void) { submit(RequestId::MotionEnd); }

// ---- texture map utilities --------------------------------------------------------------

RtVoid RiMakeTextureV(RtString picturename, RtString texturename, RtToken swrap, RtToken twrap, RtFilterFunc filterfunc,
                      RtFloat swidth, RtFloat twidth, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::MakeTexture, [&] {
    return Args{text(picturename), text(texturename), text(swrap), text(twrap), filter(filterfunc), swidth, twidth};
  }, {n, tokens, values});
}
RtVoid RiMakeTexture(RtString picturename, RtString texturename, RtToken swrap, RtToken twrap, RtFilterFunc filterfunc,
                     RtFloat swidth, RtFloat twidth, ...) {
  RI_COLLECT_PARAMS(twidth);
  RiMakeTextureV(picturename, texturename, swrap, twrap, filterfunc, swidth, twidth, RI_PARAMS);
}
RtVoid RiMakeBumpV(RtString picturename, RtString texturename, RtToken swrap, RtToken twrap, RtFilterFunc filterfunc,
                   RtFloat swidth, RtFloat twidth, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::MakeBump, [&] {
    return Args{text(picturename), text(texturename), text(swrap), text(twrap), filter(filterfunc), swidth, twidth};
  }, {n, tokens, values});
}
RtVoid RiMakeBump(RtString picturename, RtString texturename, RtToken swrap, RtToken twrap, RtFilterFunc filterfunc,
                  RtFloat swidth, RtFloat twidth, ...) {
  RI_COLLECT_PARAMS(twidth);
  RiMakeBumpV(picturename, texturename, swrap, twrap, filterfunc, swidth, twidth, RI_PARAMS);
}
RtVoid RiMakeLatLongEnvironmentV(RtString picturename, RtString texturename, RtFilterFunc filterfunc, RtFloat swidth,
                                 RtFloat twidth, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::MakeLatLongEnvironment, [&] {
    return Args{text(picturename), text(texturename), filter(filterfunc), swidth, twidth};
  }, {n, tokens, values});
}
RtVoid RiMakeLatLongEnvironment(RtString picturename, RtString texturename, RtFilterFunc filterfunc, RtFloat swidth,
                                RtFloat twidth, ...) {
  RI_COLLECT_PARAMS(twidth);
  RiMakeLatLongEnvironmentV(picturename, texturename, filterfunc, swidth, twidth, RI_PARAMS);
}
RtVoid RiMakeCubeFaceEnvironmentV(RtString px, RtString nx, RtString py, RtString ny, RtString pz, RtString nz,
                                  RtString texturename, RtFloat fov, RtFilterFunc filterfunc, RtFloat swidth,
                                  RtFloat twidth, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::MakeCubeFaceEnvironment, [&] {
    return Args{text(px), text(nx), text(py), text(ny), text(pz), text(nz), text(texturename), fov, filter(filterfunc),
                swidth, twidth};
  }, {n, tokens, values});
}
RtVoid RiMakeCubeFaceEnvironment(RtString px, RtString nx, RtString py, RtString ny, RtString pz, RtString nz,
                                 RtString texturename, RtFloat fov, RtFilterFunc filterfunc, RtFloat swidth,
                                 RtFloat twidth, ...) {
  RI_COLLECT_PARAMS(twidth);
  RiMakeCubeFaceEnvironmentV(px, nx, py, ny, pz, nz, texturename, fov, filterfunc, swidth, twidth, RI_PARAMS);
}
RtVoid RiMakeShadowV(RtString picturename, RtString texturename, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::MakeShadow, [&] { return Args{text(picturename), text(texturename)}; }, {n, tokens, values});
}
RtVoid RiMakeShadow(RtString picturename, RtString texturename, ...) {
  RI_COLLECT_PARAMS(texturename);
  RiMakeShadowV(picturename, texturename, RI_PARAMS);
}

// ---- archives ---------------------------------------------------------------------------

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
RtVoid RiReadArchiveV(RtToken name, RtArchiveCallback, RtInt n, RtToken tokens[], RtPointer values[]) {
  named(RequestId::ReadArchive, name, {n, tokens, values});
}
RtVoid RiReadArchive(RtToken name, RtArchiveCallback callback, ...) {
  RI_COLLECT_PARAMS(callback);
  RiReadArchiveV(name, callback, RI_PARAMS);
}
RI_NAMED_REQUEST(ArchiveBegin)
RtVoid RiArchiveEnd(void) { submit(RequestId::ArchiveEnd); }

// ---- conditionals and resources ---------------------------------------------------------

RtVoid RiIfBegin(RtString condition) {
  submit(RequestId::IfBegin, [&] { return Args{text(condition)}; });
}
RtVoid RiElseIf(RtString condition) {
  submit(RequestId::ElseIf, [&] { return Args{text(condition)}; });
}
RtVoid RiElse(void) { submit(RequestId::Else); }
RtVoid RiIfEnd(void) { submit(RequestId::IfEnd); }
RtVoid RiResourceV(RtToken handle, RtToken type, RtInt n, RtToken tokens[], RtPointer values[]) {
  submit(RequestId::Resource, [&] { return Args{text(handle), text(type)}; }, {n, tokens, values});
}
RtVoid RiResource(RtToken handle, RtToken type, ...) {
  RI_COLLECT_PARAMS(type);
  RiResourceV(handle, type, RI_PARAMS);
}
RtVoid RiResourceBegin(void) { submit(RequestId::ResourceBegin); }
RtVoid RiResourceEnd(void) { submit(RequestId::ResourceEnd); }

}  // extern "C"
