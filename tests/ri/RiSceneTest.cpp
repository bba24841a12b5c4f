// A scene written through the C API, read back with ribfarm's reader: each request with its
// exact arguments and parameters, parameter lengths taken from the primitive, the Basis and
// ColorSamples in force, declarations and handles.
#include <numeric>

#include "renderer/rib/ArgumentViews.h"
#include "tests/ri/RiTestSupport.h"

namespace ribfarm::ri::test {
namespace {

using rib::FloatArray;
using rib::IntArray;
using rib::RequestId;
using rib::StringArray;

FloatArray iota(size_t n, float start = 0.f) {
  FloatArray v(n);
  std::iota(v.begin(), v.end(), start);
  return v;
}

// Walks the requests read back in order.
class Cursor {
 public:
  explicit Cursor(const std::vector<rib::Request>& r) : requests_(r) {}
  const rib::Request& next(RequestId id) {
    static const rib::Request none;
    EXPECT_LT(at_, requests_.size()) << "ran out of requests, wanted " << rib::requestName(id);
    if (at_ >= requests_.size()) return none;
    const rib::Request& r = requests_[at_++];
    EXPECT_EQ(r.name(), rib::requestName(id)) << "request " << at_ - 1;
    return r;
  }
  // The next request's arguments by name; fails the test when it is another request.
  template <class View>
  View next() {
    return View{next(View::id)};
  }
  bool done() const { return at_ == requests_.size(); }

 private:
  const std::vector<rib::Request>& requests_;
  size_t at_ = 0;
};

class RiSceneTest : public RiTest {};

TEST_F(RiSceneTest, OptionsLightsAndPolygons) {
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RiFormat(640, 480, 1.0f);
  RtFloat fov = 45;
  RiProjection(RI_PERSPECTIVE, RI_FOV, &fov, RI_NULL);
  RiDisplay("out.tif", RI_FILE, RI_RGBA, RI_NULL);
  RiPixelFilter(RiCatmullRomFilter, 3, 3);
  RiWorldBegin();
  RtFloat intensity = 0.25f;
  RtLightHandle ambient = RiLightSource(RI_AMBIENTLIGHT, RI_INTENSITY, &intensity, RI_NULL);
  RtPoint from = {1, 2, 3}, to = {0, 0, 0};
  RtFloat cone = 0.5f;
  RtLightHandle spot = RiLightSource(RI_SPOTLIGHT, RI_FROM, from, RI_TO, to, RI_CONEANGLE, &cone, RI_NULL);
  RiIlluminate(ambient, RI_FALSE);
  RiAttributeBegin();
  RtToken declared = RiDeclare("bumpscale", "uniform float");
  RtFloat kd = 0.7f, bump = 2, sheen[3] = {0.1f, 0.2f, 0.3f};
  RiSurface(RI_PLASTIC, RI_KD, &kd, declared, &bump, "uniform color sheen", sheen, RI_NULL);
  FloatArray P = iota(12), N = iota(12, 100), Cs = iota(12, 200), st = iota(8, 300);
  RiPolygon(4, RI_P, P.data(), RI_N, N.data(), RI_CS, Cs.data(), RI_ST, st.data(), RI_NULL);
  FloatArray gp = iota(7 * 3);
  RtInt loopverts[2] = {4, 3};
  RiGeneralPolygon(2, loopverts, RI_P, gp.data(), RI_NULL);
  RtInt nverts[2] = {3, 3}, verts[6] = {0, 1, 2, 2, 1, 3};
  FloatArray pp = iota(4 * 3), faceColor = iota(2 * 3, 50);
  RiPointsPolygons(2, nverts, verts, RI_P, pp.data(), "uniform color Cf", faceColor.data(), RI_NULL);
  RiAttributeEnd();
  RiWorldEnd();
  RiEnd();

  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty()) << rb.diagnostics.front().format();
  ASSERT_FALSE(rb.comments.empty());
  EXPECT_EQ(rb.comments[0], std::make_pair(std::string("RenderMan RIB"), true));
  Cursor c(rb.requests);
  EXPECT_EQ(c.next<rib::versionArgs>().version(), 3.04f);
  const auto format = c.next<rib::FormatArgs>();
  EXPECT_EQ(format.xresolution(), 640);
  EXPECT_EQ(format.yresolution(), 480);
  EXPECT_EQ(format.pixelaspectratio(), 1.0f);
  const auto& projection = c.next(RequestId::Projection);
  EXPECT_EQ(projection.arg<rib::ProjectionArgs>().name(), "perspective");
  EXPECT_EQ(floatParam(projection, "fov"), FloatArray{45});
  const auto display = c.next<rib::DisplayArgs>();
  EXPECT_EQ(display.name(), "out.tif");
  EXPECT_EQ(display.type(), "file");
  EXPECT_EQ(display.mode(), "rgba");
  const auto filter = c.next<rib::PixelFilterArgs>();
  EXPECT_EQ(filter.filterfunc(), "catmull-rom");
  EXPECT_EQ(filter.xwidth(), 3.f);
  c.next(RequestId::WorldBegin);
  const auto& amb = c.next(RequestId::LightSource);
  EXPECT_EQ(amb.arg<rib::LightSourceArgs>().name(), "ambientlight");
  EXPECT_EQ(amb.arg<rib::LightSourceArgs>().light(), rib::Arg(1));
  EXPECT_EQ(floatParam(amb, "intensity"), FloatArray{0.25f});
  const auto& sp = c.next(RequestId::LightSource);
  EXPECT_EQ(sp.arg<rib::LightSourceArgs>().light(), rib::Arg(2));
  EXPECT_EQ(reinterpret_cast<intptr_t>(spot), 2);
  EXPECT_EQ(floatParam(sp, "from"), (FloatArray{1, 2, 3}));
  EXPECT_EQ(floatParam(sp, "to"), (FloatArray{0, 0, 0}));
  EXPECT_EQ(floatParam(sp, "coneangle"), FloatArray{0.5f});
  const auto illum = c.next<rib::IlluminateArgs>();
  EXPECT_EQ(illum.light(), rib::Arg(1));
  EXPECT_EQ(illum.onoff(), 0);
  c.next(RequestId::AttributeBegin);
  const auto declare = c.next<rib::DeclareArgs>();
  EXPECT_EQ(declare.name(), "bumpscale");
  EXPECT_EQ(declare.declaration(), "uniform float");
  EXPECT_STREQ(declared, "bumpscale");
  const auto& surface = c.next(RequestId::Surface);
  EXPECT_EQ(surface.arg<rib::SurfaceArgs>().name(), "plastic");
  ASSERT_EQ(surface.params.size(), 3u);
  EXPECT_EQ(floatParam(surface, "Kd"), FloatArray{0.7f});
  EXPECT_EQ(floatParam(surface, "bumpscale"), FloatArray{2});
  EXPECT_EQ(surface.params[2].token, "uniform color sheen");
  EXPECT_EQ(surface.params[2].decl.type, rib::ValueType::Color);
  EXPECT_EQ(floatParam(surface, "sheen"), (FloatArray{0.1f, 0.2f, 0.3f}));
  const auto& polygon = c.next(RequestId::Polygon);
  EXPECT_EQ(floatParam(polygon, "P"), P);
  EXPECT_EQ(floatParam(polygon, "N"), N);
  EXPECT_EQ(floatParam(polygon, "Cs"), Cs);
  EXPECT_EQ(floatParam(polygon, "st"), st);
  const auto& general = c.next(RequestId::GeneralPolygon);
  EXPECT_EQ(general.arg<rib::GeneralPolygonArgs>().nvertices(), (IntArray{4, 3}));
  EXPECT_EQ(floatParam(general, "P"), gp);
  const auto& mesh = c.next(RequestId::PointsPolygons);
  EXPECT_EQ(mesh.arg<rib::PointsPolygonsArgs>().nvertices(), (IntArray{3, 3}));
  EXPECT_EQ(mesh.arg<rib::PointsPolygonsArgs>().vertices(), (IntArray{0, 1, 2, 2, 1, 3}));
  EXPECT_EQ(floatParam(mesh, "P"), pp);  // 4 vertices: the largest index is 3
  EXPECT_EQ(floatParam(mesh, "Cf"), faceColor);  // one color per face
  c.next(RequestId::AttributeEnd);
  c.next(RequestId::WorldEnd);
  EXPECT_TRUE(c.done());
  EXPECT_TRUE(reportedErrors().empty());
}

TEST_F(RiSceneTest, PatchesFollowTheBasisInForce) {
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RiWorldBegin();
  // Bezier (step 3): nu=7 gives 2 patches in u, nv=4 one in v; varying is 3 x 2.
  FloatArray P1 = iota(7 * 4 * 3), C1 = iota(6 * 3);
  RiPatchMesh(RI_BICUBIC, 7, RI_NONPERIODIC, 4, RI_NONPERIODIC, RI_P, P1.data(), RI_CS, C1.data(), RI_NULL);
  RiAttributeBegin();
  RiBasis(RiBSplineBasis, RI_BSPLINESTEP, RiCatmullRomBasis, RI_CATMULLROMSTEP);
  // Step 1: u periodic nu=4 gives 4 varying, v nonperiodic nv=5 gives 2 patches, 3 varying.
  FloatArray P2 = iota(4 * 5 * 3), s2 = iota(12);
  RiPatchMesh(RI_BICUBIC, 4, RI_PERIODIC, 5, RI_NONPERIODIC, RI_P, P2.data(), RI_S, s2.data(), RI_NULL);
  // Cubic curves use the v step: 4 vertices -> 2 varying, 7 -> 5.
  RtInt nverts[2] = {4, 7};
  FloatArray cp = iota(11 * 3), width = iota(7, 1);
  RiCurves(RI_CUBIC, 2, nverts, RI_NONPERIODIC, RI_P, cp.data(), RI_WIDTH, width.data(), RI_NULL);
  RtBasis custom = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}};
  RiBasis(custom, 2, RiPowerBasis, RI_POWERSTEP);
  RiAttributeEnd();
  // AttributeEnd brings the Bezier basis back: 4x4 is one patch, 4 varying values.
  FloatArray P3 = iota(16 * 3), C3 = iota(4 * 3);
  RiPatchMesh(RI_BICUBIC, 4, RI_NONPERIODIC, 4, RI_NONPERIODIC, RI_P, P3.data(), RI_CS, C3.data(), RI_NULL);
  FloatArray bp = iota(4 * 3);
  RiPatch(RI_BILINEAR, RI_P, bp.data(), RI_NULL);
  // NuPatch: 4x2 control points of order 4 and 2, one uniform value, Pw homogeneous.
  RtFloat uknot[8] = {0, 0, 0, 0, 1, 1, 1, 1}, vknot[4] = {0, 0, 1, 1};
  FloatArray Pw = iota(8 * 4);
  RtFloat patchId = 7;
  RiNuPatch(4, 4, uknot, 0, 1, 2, 2, vknot, 0, 1, RI_PW, Pw.data(), "uniform float id", &patchId, RI_NULL);
  RtInt ncurves[1] = {1}, order[1] = {2}, n[1] = {3};
  RtFloat knot[5] = {0, 0, 0.5f, 1, 1}, tmin[1] = {0}, tmax[1] = {1}, u[3] = {0, 1, 0}, v[3] = {0, 0, 1}, w[3] = {1, 1, 1};
  RiTrimCurve(1, ncurves, order, knot, tmin, tmax, n, u, v, w);
  RiWorldEnd();
  RiEnd();

  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty());
  Cursor c(rb.requests);
  c.next(RequestId::version);
  c.next(RequestId::WorldBegin);
  const auto& m1 = c.next(RequestId::PatchMesh);
  EXPECT_EQ(m1.arg<rib::PatchMeshArgs>().type(), "bicubic");
  EXPECT_EQ(m1.arg<rib::PatchMeshArgs>().nu(), 7);
  EXPECT_EQ(m1.arg<rib::PatchMeshArgs>().uwrap(), "nonperiodic");
  EXPECT_EQ(floatParam(m1, "P"), P1);
  EXPECT_EQ(floatParam(m1, "Cs"), C1);
  c.next(RequestId::AttributeBegin);
  const auto basis = c.next<rib::BasisArgs>();
  EXPECT_EQ(basis.ubasis(), rib::Arg("b-spline"));
  EXPECT_EQ(basis.ustep(), 1);
  EXPECT_EQ(basis.vbasis(), rib::Arg("catmull-rom"));
  const auto& m2 = c.next(RequestId::PatchMesh);
  EXPECT_EQ(floatParam(m2, "P"), P2);
  EXPECT_EQ(floatParam(m2, "s"), s2);
  const auto& curves = c.next(RequestId::Curves);
  EXPECT_EQ(curves.arg<rib::CurvesArgs>().type(), "cubic");
  EXPECT_EQ(curves.arg<rib::CurvesArgs>().nvertices(), (IntArray{4, 7}));
  EXPECT_EQ(floatParam(curves, "P"), cp);
  EXPECT_EQ(floatParam(curves, "width"), width);
  const auto customBasis = c.next<rib::BasisArgs>();
  EXPECT_EQ(customBasis.ubasis(), rib::Arg(iota(16, 1)));
  EXPECT_EQ(customBasis.ustep(), 2);
  EXPECT_EQ(customBasis.vbasis(), rib::Arg("power"));
  c.next(RequestId::AttributeEnd);
  const auto& m3 = c.next(RequestId::PatchMesh);
  EXPECT_EQ(floatParam(m3, "Cs"), C3);
  EXPECT_EQ(floatParam(c.next(RequestId::Patch), "P"), bp);
  const auto& nu = c.next(RequestId::NuPatch);
  const auto nuArgs = nu.arg<rib::NuPatchArgs>();
  EXPECT_EQ(nuArgs.nu(), 4);
  EXPECT_EQ(nuArgs.uknot(), FloatArray(uknot, uknot + 8));
  EXPECT_EQ(nuArgs.vknot(), FloatArray(vknot, vknot + 4));
  EXPECT_EQ(nuArgs.vmax(), 1.f);
  EXPECT_EQ(floatParam(nu, "Pw"), Pw);
  EXPECT_EQ(floatParam(nu, "id"), FloatArray{7});
  const auto trim = c.next<rib::TrimCurveArgs>();
  EXPECT_EQ(trim.ncurves(), IntArray{1});
  EXPECT_EQ(trim.knot(), FloatArray(knot, knot + 5));
  EXPECT_EQ(trim.w(), FloatArray(w, w + 3));
  c.next(RequestId::WorldEnd);
  EXPECT_TRUE(c.done());
  EXPECT_TRUE(reportedErrors().empty());
}

void userProcedural(RtPointer data, RtFloat detail) {
  EXPECT_EQ(detail, RtFloat(RI_INFINITY));
  RiSphere(*static_cast<RtFloat*>(data), -1, 1, 360, RI_NULL);
}

int freed = 0;
void countFree(RtPointer) { ++freed; }

TEST_F(RiSceneTest, QuadricsSubdivisionPointsObjectsMotionProcedurals) {
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RiWorldBegin();
  FloatArray Cs = iota(4 * 3);
  RiSphere(1, -1, 1, 360, RI_CS, Cs.data(), RI_NULL);
  RiCone(2, 1, 180, RI_NULL);
  RiCylinder(1, 0, 2, 90, RI_NULL);
  RtPoint p1 = {1, 0, 0}, p2 = {0, 1, 1};
  RiHyperboloid(p1, p2, 270, RI_NULL);
  RiParaboloid(1, 0, 2, 360, RI_NULL);
  RiDisk(0.5f, 1, 360, RI_NULL);
  RiTorus(2, 0.5f, 0, 360, 360, RI_NULL);
  RtInt nverts[1] = {4}, verts[4] = {0, 1, 2, 3};
  RtToken tags[2] = {RI_INTERPOLATEBOUNDARY, RI_CREASE};
  RtInt nargs[4] = {0, 0, 2, 1}, intargs[2] = {0, 1};
  RtFloat floatargs[1] = {2.5f};
  FloatArray P = iota(12), uv = iota(8);
  RiSubdivisionMesh(RI_CATMULLCLARK, 1, nverts, verts, 2, tags, nargs, intargs, floatargs, RI_P, P.data(),
                    "facevarying float[2] uv", uv.data(), RI_NULL);
  RiSubdivisionMesh("loop", 1, nverts, verts, 0, nullptr, nullptr, nullptr, nullptr, RI_P, P.data(), RI_NULL);
  FloatArray pts = iota(9);
  RtFloat cw = 0.1f;
  RiPoints(3, RI_P, pts.data(), RI_CONSTANTWIDTH, &cw, RI_NULL);
  RtInt code[2] = {1001, 0};
  RtFloat flt[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  RtToken noStrings[1] = {nullptr};
  RiBlobby(1, 2, code, 16, flt, 0, noStrings, RI_NULL);
  RtObjectHandle object = RiObjectBegin();
  RiSphere(1, -1, 1, 360, RI_NULL);
  RiObjectEnd();
  RiObjectInstance(object);
  RiMotionBegin(2, 0.0f, 1.0f);
  RiTranslate(0, 0, 0);
  RiTranslate(1, 0, 0);
  RiMotionEnd();
  RtString archive[1] = {"sub.rib"};
  RtBound bound = {-1, 1, -1, 1, -1, 1};
  freed = 0;
  RiProcedural(archive, bound, RiProcDelayedReadArchive, countFree);
  RtFloat radius = 3;
  RiProcedural(&radius, bound, userProcedural, countFree);
  EXPECT_EQ(freed, 2);
  RiWorldEnd();
  RiEnd();

  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty());
  Cursor c(rb.requests);
  c.next(RequestId::version);
  c.next(RequestId::WorldBegin);
  const auto& sphere = c.next(RequestId::Sphere);
  EXPECT_EQ(sphere.args, (std::vector<rib::Arg>{1.f, -1.f, 1.f, 360.f}));
  EXPECT_EQ(floatParam(sphere, "Cs"), Cs);  // varying on a quadric: 4 values
  EXPECT_EQ(c.next(RequestId::Cone).args, (std::vector<rib::Arg>{2.f, 1.f, 180.f}));
  EXPECT_EQ(c.next(RequestId::Cylinder).args, (std::vector<rib::Arg>{1.f, 0.f, 2.f, 90.f}));
  EXPECT_EQ(c.next(RequestId::Hyperboloid).args, (std::vector<rib::Arg>{FloatArray{1, 0, 0}, FloatArray{0, 1, 1}, 270.f}));
  EXPECT_EQ(c.next(RequestId::Paraboloid).args, (std::vector<rib::Arg>{1.f, 0.f, 2.f, 360.f}));
  EXPECT_EQ(c.next(RequestId::Disk).args, (std::vector<rib::Arg>{0.5f, 1.f, 360.f}));
  EXPECT_EQ(c.next(RequestId::Torus).args, (std::vector<rib::Arg>{2.f, 0.5f, 0.f, 360.f, 360.f}));
  const auto& subdiv = c.next(RequestId::SubdivisionMesh);
  const auto subdivArgs = subdiv.arg<rib::SubdivisionMeshArgs>();
  EXPECT_EQ(subdivArgs.scheme(), "catmull-clark");
  EXPECT_EQ(subdivArgs.tags(), (StringArray{"interpolateboundary", "crease"}));
  EXPECT_EQ(subdivArgs.nargs(), (IntArray{0, 0, 2, 1}));
  EXPECT_EQ(subdivArgs.intargs(), (IntArray{0, 1}));
  EXPECT_EQ(subdivArgs.floatargs(), FloatArray{2.5f});
  EXPECT_EQ(floatParam(subdiv, "uv"), uv);
  const auto& loop = c.next(RequestId::SubdivisionMesh);
  EXPECT_EQ(loop.args.size(), 3u);  // no tags: the short form
  const auto& points = c.next(RequestId::Points);
  EXPECT_EQ(floatParam(points, "P"), pts);
  EXPECT_EQ(floatParam(points, "constantwidth"), FloatArray{0.1f});
  const auto blobby = c.next<rib::BlobbyArgs>();
  EXPECT_EQ(blobby.nleaf(), 1);
  EXPECT_EQ(blobby.code(), (IntArray{1001, 0}));
  EXPECT_EQ(blobby.flt().size(), 16u);
  EXPECT_EQ(c.next<rib::ObjectBeginArgs>().handle(), rib::Arg(1));
  c.next(RequestId::Sphere);
  c.next(RequestId::ObjectEnd);
  EXPECT_EQ(c.next<rib::ObjectInstanceArgs>().handle(), rib::Arg(1));
  EXPECT_EQ(c.next<rib::MotionBeginArgs>().times(), (FloatArray{0, 1}));
  c.next(RequestId::Translate);
  EXPECT_EQ(c.next(RequestId::Translate).args, (std::vector<rib::Arg>{1.f, 0.f, 0.f}));
  c.next(RequestId::MotionEnd);
  const auto procedural = c.next<rib::ProceduralArgs>();
  EXPECT_EQ(procedural.subdivfunc(), "DelayedReadArchive");
  EXPECT_EQ(procedural.data(), StringArray{"sub.rib"});
  EXPECT_EQ(procedural.bound(), FloatArray(bound, bound + 6));
  // A subdivide function of the program's own runs at once, in its own attribute block.
  c.next(RequestId::AttributeBegin);
  EXPECT_EQ(c.next<rib::SphereArgs>().radius(), 3.f);
  c.next(RequestId::AttributeEnd);
  c.next(RequestId::WorldEnd);
  EXPECT_TRUE(c.done());
  EXPECT_TRUE(reportedErrors().empty());
}

TEST_F(RiSceneTest, ColorSamplesSetTheSizeOfColors) {
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RiFrameBegin(1);
  RtFloat nRGB[6] = {1, 0, 0, 0, 1, 1}, RGBn[6] = {1, 0, 0, 1, 0, 1};
  RiColorSamples(2, nRGB, RGBn);
  RiWorldBegin();
  RtFloat two[2] = {0.25f, 0.75f};
  RiColor(two);
  RiOpacity(two);
  FloatArray P = iota(9), Cs = iota(3 * 2);
  RiPolygon(3, RI_P, P.data(), RI_CS, Cs.data(), RI_NULL);
  RiWorldEnd();
  RiFrameEnd();
  // ColorSamples is an option of the frame: three components again after FrameEnd.
  RtColor red = {1, 0, 0};
  RiColor(red);
  RiEnd();

  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty());
  Cursor c(rb.requests);
  c.next(RequestId::version);
  EXPECT_EQ(c.next<rib::FrameBeginArgs>().frame(), 1);
  const auto samples = c.next<rib::ColorSamplesArgs>();
  EXPECT_EQ(samples.nRGB(), FloatArray(nRGB, nRGB + 6));
  EXPECT_EQ(samples.RGBn(), FloatArray(RGBn, RGBn + 6));
  c.next(RequestId::WorldBegin);
  EXPECT_EQ(c.next<rib::ColorArgs>().color(), (FloatArray{0.25f, 0.75f}));
  EXPECT_EQ(c.next<rib::OpacityArgs>().color(), (FloatArray{0.25f, 0.75f}));
  EXPECT_EQ(floatParam(c.next(RequestId::Polygon), "Cs"), Cs);
  c.next(RequestId::WorldEnd);
  c.next(RequestId::FrameEnd);
  EXPECT_EQ(c.next<rib::ColorArgs>().color(), (FloatArray{1, 0, 0}));
  EXPECT_TRUE(c.done());
}

TEST_F(RiSceneTest, TransformsAttributesAndTextureUtilities) {
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RiClipping(0.1f, 100);
  RiDepthOfField(8, 0.05f, 3);
  RiShutter(0, 0.5f);
  RiPixelSamples(4, 4);
  RiExposure(1.5f, 2.2f);
  RiQuantize(RI_RGBA, 255, 0, 255, 0.5f);
  RtInt bucket[2] = {32, 32};
  RiOption("limits", "bucketsize", bucket, RI_NULL);
  RiHider(RI_HIDDEN, RI_NULL);
  RiWorldBegin();
  RiTransformBegin();
  RtMatrix m = {{1, 0, 0, 0}, {0, 2, 0, 0}, {0, 0, 3, 0}, {4, 5, 6, 1}};
  RiConcatTransform(m);
  RiRotate(30, 0, 1, 0);
  RiScale(1, 2, 3);
  RiSkew(45, 0, 1, 0, 1, 0, 0);
  RiCoordinateSystem("mine");
  RiTransformEnd();
  RtString name = "hero";
  RiAttribute(RI_IDENTIFIER, RI_NAME, &name, RI_NULL);
  RtBound b = {0, 1, 0, 1, 0, 1};
  RiBound(b);
  RiDetailRange(0, 1, 10, 20);
  RiTextureCoordinates(0, 0, 1, 0, 0, 1, 1, 1);
  RiSides(2);
  RiOrientation(RI_RH);
  RiMatte(RI_TRUE);
  RiShadingRate(0.5f);
  RiShadingInterpolation(RI_SMOOTH);
  RiGeometricApproximation(RI_FLATNESS, 0.5f);
  RiMakeTexture("in.tif", "out.tx", RI_PERIODIC, RI_CLAMP, RiGaussianFilter, 2, 2, RI_NULL);
  RiMakeShadow("z.tif", "z.shd", RI_NULL);
  RiReadArchive("part.rib", nullptr, RI_NULL);
  RiWorldEnd();
  RiEnd();

  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty());
  Cursor c(rb.requests);
  c.next(RequestId::version);
  EXPECT_EQ(c.next(RequestId::Clipping).args, (std::vector<rib::Arg>{0.1f, 100.f}));
  EXPECT_EQ(c.next(RequestId::DepthOfField).args, (std::vector<rib::Arg>{8.f, 0.05f, 3.f}));
  c.next(RequestId::Shutter);
  c.next(RequestId::PixelSamples);
  c.next(RequestId::Exposure);
  EXPECT_EQ(c.next(RequestId::Quantize).args, (std::vector<rib::Arg>{std::string("rgba"), 255, 0, 255, 0.5f}));
  const auto& option = c.next(RequestId::Option);
  EXPECT_EQ(option.arg<rib::OptionArgs>().name(), "limits");
  ASSERT_EQ(option.params.size(), 1u);
  EXPECT_EQ(*option.params[0].ints(), (IntArray{32, 32}));
  EXPECT_EQ(c.next<rib::HiderArgs>().type(), "hidden");
  c.next(RequestId::WorldBegin);
  c.next(RequestId::TransformBegin);
  EXPECT_EQ(c.next<rib::ConcatTransformArgs>().transform(), (FloatArray{1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 4, 5, 6, 1}));
  c.next(RequestId::Rotate);
  c.next(RequestId::Scale);
  EXPECT_EQ(c.next<rib::SkewArgs>().skew(), (FloatArray{45, 0, 1, 0, 1, 0, 0}));
  EXPECT_EQ(c.next<rib::CoordinateSystemArgs>().space(), "mine");
  c.next(RequestId::TransformEnd);
  const auto& attribute = c.next(RequestId::Attribute);
  EXPECT_EQ(attribute.arg<rib::AttributeArgs>().name(), "identifier");
  ASSERT_EQ(attribute.params.size(), 1u);
  EXPECT_EQ(*attribute.params[0].strings(), StringArray{"hero"});
  EXPECT_EQ(c.next<rib::BoundArgs>().bound(), FloatArray(b, b + 6));
  EXPECT_EQ(c.next<rib::DetailRangeArgs>().range(), (FloatArray{0, 1, 10, 20}));
  EXPECT_EQ(c.next<rib::TextureCoordinatesArgs>().st(), (FloatArray{0, 0, 1, 0, 0, 1, 1, 1}));
  EXPECT_EQ(c.next<rib::SidesArgs>().nsides(), 2);
  EXPECT_EQ(c.next<rib::OrientationArgs>().orientation(), "rh");
  EXPECT_EQ(c.next<rib::MatteArgs>().onoff(), 1);
  c.next(RequestId::ShadingRate);
  EXPECT_EQ(c.next<rib::ShadingInterpolationArgs>().type(), "smooth");
  c.next(RequestId::GeometricApproximation);
  const auto texture = c.next<rib::MakeTextureArgs>();
  EXPECT_EQ(texture.swrap(), "periodic");
  EXPECT_EQ(texture.filterfunc(), "gaussian");
  c.next(RequestId::MakeShadow);
  EXPECT_EQ(c.next<rib::ReadArchiveArgs>().name(), "part.rib");
  c.next(RequestId::WorldEnd);
  EXPECT_TRUE(c.done());
  EXPECT_TRUE(reportedErrors().empty());
}

TEST_F(RiSceneTest, ArchiveRecordsAndErrorHandlerRequests) {
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RiArchiveRecord(RI_COMMENT, "frame %d of %s", 3, "shot\nsecond line");
  RiArchiveRecord(RI_STRUCTURE, "Frames %d", 10);
  RiArchiveRecord(RI_VERBATIM, "Sphere %g -1 1 360\n", 2.0);
  RiErrorHandler(RiErrorIgnore);
  RiErrorHandler(recordError);  // not a standard handler: not written
  RiEnd();

  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty());
  std::vector<std::pair<std::string, bool>> comments = {
      {"RenderMan RIB", true}, {"frame 3 of shot", false}, {"second line", false}, {"Frames 10", true}};
  EXPECT_EQ(rb.comments, comments);
  Cursor c(rb.requests);
  c.next(RequestId::version);
  EXPECT_EQ(c.next<rib::SphereArgs>().radius(), 2.f);
  EXPECT_EQ(c.next<rib::ErrorHandlerArgs>().handler(), "ignore");
  EXPECT_TRUE(c.done());
}

TEST_F(RiSceneTest, ContextsAreIndependentAndSwitchable) {
  std::string first = outputPath("-1.rib"), second = outputPath("-2.rib");
  RiBegin(first.c_str());
  RtContextHandle a = RiGetContext();
  RiDeclare("onlyInA", "float");
  RiBegin(second.c_str());
  RtContextHandle b = RiGetContext();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_NE(a, b);
  RiSphere(2, -2, 2, 360, RI_NULL);
  RtFloat x = 1;
  RiSurface("s", "onlyInA", &x, RI_NULL);  // declared in the other context only
  ASSERT_EQ(reportedErrors().size(), 1u);
  EXPECT_EQ(reportedErrors()[0].code, RIE_BADTOKEN);
  RiContext(a);
  EXPECT_EQ(RiGetContext(), a);
  RiSphere(1, -1, 1, 360, RI_NULL);
  RiEnd();
  EXPECT_EQ(RiGetContext(), nullptr);
  RiContext(b);
  RiCone(1, 1, 360, RI_NULL);
  RiEnd();

  ReadBack ra = readBack(first), rb = readBack(second);
  ASSERT_EQ(ra.requests.size(), 3u);
  EXPECT_EQ(ra.requests[1].id, RequestId::Declare);
  EXPECT_EQ(ra.requests[2].arg<rib::SphereArgs>().radius(), 1.f);
  ASSERT_EQ(rb.requests.size(), 4u);
  EXPECT_EQ(rb.requests[1].arg<rib::SphereArgs>().radius(), 2.f);
  EXPECT_EQ(rb.requests[2].params.size(), 0u);
  EXPECT_EQ(rb.requests[3].id, RequestId::Cone);
}

}  // namespace
}  // namespace ribfarm::ri::test
