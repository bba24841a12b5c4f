// Depth and shadow maps: z, zfile and shadow displays with the camera's matrices, MakeShadow,
// shadow() with percentage-closer filtering over a map rendered in an earlier frame of the same
// RIB, against the ray-traced shadow of the same light ("raytrace") and against Pixie; maps
// that are missing, unreadable or of the wrong size; extreme filter parameters.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "renderer/image/ImageDifference.h"
#include "renderer/rib/RequestTee.h"
#include "renderer/shading/ShadowMap.h"
#include "renderer/shading/Texture.h"
#include "tests/shading/ShadingTestSupport.h"
#include "tests/support/PixiePeer.h"

namespace ribfarm::shading {
namespace {

namespace fs = std::filesystem;
using image::RenderedImage;
using testing::rgbAt;

// A folder of its own for each test (they run in parallel, and the maps have fixed names).
fs::path testDir() {
  fs::path dir = testing::scratchDir() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir;
}

// Every frame of the RIB file `rib`, rendered in order and written to its displays as
// ribrender does, MakeShadow requests run as they come between frames; the diagnostics as
// "FILE:LINE: REQUEST: message".
struct Rendered {
  std::vector<RenderedImage> frames;
  std::vector<std::string> messages;
};
Rendered renderFile(const fs::path& rib, const render::RenderSettings& settings = {}) {
  Rendered out;
  auto sink = [&](const rib::Diagnostic& d) { out.messages.push_back(d.format()); };
  state::GraphicsState gs(
      [&](std::shared_ptr<const state::FrameScene> f) {
        auto image = render::renderFrame(*f, settings, sink);
        if (!image) return;
        display::writeDisplays(*f, *image, {}, sink);
        out.frames.push_back(std::move(*image));
      },
      sink);
  TextureMaker maker(sink);
  rib::RequestTee both({&gs, &maker});
  rib::RibReader reader(both, sink);
  reader.readFile(rib.string());
  gs.finish();
  return out;
}

fs::path writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// The scene: a spot light 5 above the floor y = 0, pointing down; a sphere of radius 1 at
// height 1.5 under it; the camera 9 away, 30 degrees above. The light's cone is 0.55 rad, its
// shadow map a perspective view from the light with a 70-degree field of view (the cone, 63
// degrees, with its edge).
const std::string kWorld =
    "TransformBegin\nTranslate 0 1.5 0\nSphere 1 -1 1 360\nTransformEnd\n"
    "Polygon \"P\" [-4 0 -4  -4 0 4  4 0 4  4 0 -4]\n";

// Frame 1 renders the map `map` through `display` ("shadow", or "zfile" then MakeShadow into
// map), at `size` pixels square; frame 2 the lit scene with `shadowname` (and `light`'s other
// parameters).
std::string twoPassScene(const std::string& map, const std::string& display, int size, const std::string& shadowname,
                         const std::string& light = "\"bias\" 0.05") {
  const std::string depth = display == "zfile" ? map + ".zfile" : map;
  std::string rib = "FrameBegin 1\nDisplay \"" + depth + "\" \"" + display + "\" \"z\"\nFormat " + std::to_string(size) + " " +
                    std::to_string(size) +
                    " 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" 70\n"
                    "Rotate -90 1 0 0\nTranslate 0 -5 0\nWorldBegin\n" + kWorld + "WorldEnd\nFrameEnd\n";
  if (display == "zfile") rib += "MakeShadow \"" + depth + "\" \"" + map + "\"\n";
  rib += "FrameBegin 2\nDisplay \"" + map + ".lit.tif\" \"file\" \"rgba\"\nFormat 100 75 1\nPixelSamples 2 2\nQuantize \"rgba\" 0 0 0 0\n"
         "Projection \"perspective\" \"fov\" 45\nTranslate 0 0 9\nRotate -30 1 0 0\nWorldBegin\n"
         "LightSource \"shadowspot\" 1 \"from\" [0 5 0] \"to\" [0 0 0] \"intensity\" 30 \"coneangle\" 0.55 "
         "\"conedeltaangle\" 0.1 \"string shadowname\" \"" + shadowname + "\" " + light + "\nSurface \"matte\"\n" + kWorld +
         "WorldEnd\nFrameEnd\n";
  return rib;
}

// PSNR over RGB alone (as PixieComparisonTest's): over all four channels with b's alpha made
// a's, whose share of the mean squared error is then 0.
double rgbPeakSignalToNoise(const RenderedImage& a, RenderedImage b) {
  for (size_t i = 3; i < b.rgba.size() && i < a.rgba.size(); i += 4) b.rgba[i] = a.rgba[i];
  return image::peakSignalToNoise(a, b) - 10 * std::log10(4.0 / 3.0);
}

// Pixels of frame 2: the floor in the sphere's shadow (just below it, in front), and the floor
// lit (inside the cone, beside the shadow).
constexpr int kShadowX = 50, kShadowY = 40, kLitX = 28, kLitY = 45;

TEST(DepthMaps, ZDisplaysWriteCameraDepthWithTheCameraMatrices) {
  const fs::path dir = testDir();
  // A plane facing the camera 3 ahead of it fills the frame: every pixel's depth is 3.
  const std::string camera = "Format 32 16 1\nPixelSamples 2 2\nProjection \"perspective\" \"fov\" 60\nTranslate 0 0 3\n";
  const std::string plane = "WorldBegin\nPolygon \"P\" [-10 -10 0  -10 10 0  10 10 0  10 -10 0]\nWorldEnd\n";
  struct Case {
    std::string type, name, format;
  };
  for (const auto& [type, name, format] : {Case{"file", "depth.tif", "tiff"}, Case{"zfile", "depth.zfile", "tiff"},
                                           Case{"shadow", "depth.shad", "tiff"}, Case{"shadow", "depth.exr", "openexr"}}) {
    const fs::path file = dir / name;
    renderFile(writeFile(dir / "z.rib", "Display \"" + file.string() + "\" \"" + type + "\" \"z\"\n" + camera + plane));
    auto in = OIIO::ImageInput::open(file.string());
    ASSERT_TRUE(in) << name << ": " << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(in->format_name(), format) << name;
    ASSERT_EQ(spec.nchannels, 1) << name;
    std::vector<float> z(size_t(spec.width) * size_t(spec.height));
    ASSERT_TRUE(in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, z.data()));
    for (float v : z) ASSERT_NEAR(v, 3.f, 1e-5f) << name;
    const OIIO::ParamValue* toCamera = spec.find_attribute("worldtocamera", OIIO::TypeMatrix44);
    const OIIO::ParamValue* toScreen = spec.find_attribute("worldtoscreen", OIIO::TypeMatrix44);
    ASSERT_TRUE(toCamera && toScreen) << name;
    EXPECT_FLOAT_EQ(static_cast<const float*>(toCamera->data())[14], 3.f);  // the Translate
    // The screen window [-2, 2] x [-1, 1] onto [-1, 1]^2: x by cot(30)/2, y by cot(30).
    EXPECT_NEAR(static_cast<const float*>(toScreen->data())[0], std::sqrt(3.f) / 2, 1e-5f);
    EXPECT_NEAR(static_cast<const float*>(toScreen->data())[5], std::sqrt(3.f), 1e-5f);
    if (type == "shadow") {
      EXPECT_GT(spec.tile_width, 0);
      EXPECT_EQ(spec.get_string_attribute("textureformat"), "Shadow");
    }
  }
}

TEST(DepthMaps, AShadowDisplayWithAnotherModeWarnsAndStoresDepth) {
  const fs::path dir = testDir();
  auto r = renderFile(writeFile(dir / "m.rib", "Display \"" + (dir / "m.shad").string() +
                                                   "\" \"shadow\" \"rgba\"\nFormat 8 8 1\nWorldBegin\nWorldEnd\n"));
  EXPECT_TRUE(testing::anyMessage(r.messages, "holds depth alone; mode \"rgba\" read as \"z\"")) << ::testing::PrintToString(r.messages);
  auto in = OIIO::ImageInput::open((dir / "m.shad").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 1);
}

// The map's shadows are the traced shadows: the same light, "raytrace" as its map's name.
TEST(ShadowMaps, ATwoPassSceneShadowsAsRayTracedShadows) {
  const fs::path dir = testDir();
  const std::string map = (dir / "spot.shad").string();
  // Every sample shaded: with shading cells, a cell on the shadow's edge takes its centre's
  // answer for all its samples, and the two methods' edges differ by whole cells (44.2 dB).
  const std::string& everySample = testing::kEverySampleShaded;
  auto mapped = renderFile(writeFile(dir / "map.rib", everySample + twoPassScene(map, "shadow", 512, map)));
  auto traced = renderFile(writeFile(dir / "traced.rib", everySample + twoPassScene(map, "shadow", 512, "raytrace")));
  auto unshadowed = renderFile(writeFile(dir / "none.rib", everySample + twoPassScene(map, "shadow", 512, "")));
  ASSERT_EQ(mapped.frames.size(), 2u) << ::testing::PrintToString(mapped.messages);
  ASSERT_EQ(traced.frames.size(), 2u);
  ASSERT_EQ(unshadowed.frames.size(), 2u);
  EXPECT_TRUE(mapped.messages.empty()) << ::testing::PrintToString(mapped.messages);
  const RenderedImage &m = mapped.frames[1], &t = traced.frames[1], &u = unshadowed.frames[1];
  testing::keepRender(m, "shadowmap_spot");
  testing::keepRender(t, "shadowmap_spot_traced");
  // The floor under the sphere: dark with the map and traced, lit without shadows.
  EXPECT_LT(rgbAt(m, kShadowX, kShadowY).x, 0.01f);
  EXPECT_LT(rgbAt(t, kShadowX, kShadowY).x, 0.01f);
  EXPECT_GT(rgbAt(u, kShadowX, kShadowY).x, 0.3f);
  // Beside it the floor is lit as without shadows (no self-shadowing).
  EXPECT_GT(rgbAt(m, kLitX, kLitY).x, 0.3f);
  EXPECT_NEAR(rgbAt(m, kLitX, kLitY).x, rgbAt(u, kLitX, kLitY).x, 1e-6f);
  EXPECT_EQ(m.rgba.size(), t.rgba.size());
  const double db = rgbPeakSignalToNoise(m, t);
  std::printf("[   PSNR   ] shadow map 512^2 against ray-traced shadows: %.1f dB\n", db);
  EXPECT_GT(db, 45.0);  // measured 49.3 dB: the shadow's edge, one map texel wide
  EXPECT_LT(rgbPeakSignalToNoise(u, t), 25.0);  // what a map that shadows nothing scores
}

// Each lookup depends on the point alone: any thread count, bucket size or crop window gives
// the same pixels, with the midpoint depth filter's extra rays in the map's pass.
TEST(ShadowMaps, PixelsAreTheSameForAnyThreadsBucketsAndCrop) {
  const fs::path dir = testDir();
  const std::string map = (dir / "spot.shad").string();
  std::string rib = twoPassScene(map, "shadow", 128, map, "\"bias\" 0.02 \"blur\" 0.01");
  rib.insert(rib.find("Format 128"), "Hider \"hidden\" \"depthfilter\" \"midpoint\"\n");
  const fs::path file = writeFile(dir / "scene.rib", rib);
  auto one = renderFile(file, {1, 32, {}, {}, nullptr});
  auto many = renderFile(file, {2, 7, {}, {}, nullptr});
  ASSERT_EQ(one.frames.size(), 2u) << ::testing::PrintToString(one.messages);
  ASSERT_EQ(many.frames.size(), 2u);
  EXPECT_EQ(one.frames[0].depth, many.frames[0].depth);
  EXPECT_EQ(one.frames[1].rgba, many.frames[1].rgba);
  EXPECT_LT(rgbAt(one.frames[1], kShadowX, kShadowY).x, 0.01f);
  // Frame 2's right half alone, over the map frame 1 left: its pixels are the full frame's.
  const fs::path second = writeFile(dir / "second.rib", rib.substr(rib.find("FrameBegin 2")));
  auto half = renderFile(second, {2, 16, std::array<float, 4>{0.5f, 1, 0, 1}, {}, nullptr});
  ASSERT_EQ(half.frames.size(), 1u);
  const RenderedImage& h = half.frames[0];
  for (int y = 0; y < h.height; ++y)
    for (int x = h.x0; x < h.x0 + h.width; ++x) ASSERT_EQ(rgbAt(h, x, y).x, rgbAt(one.frames[1], x, y).x) << x << "," << y;
}

TEST(ShadowMaps, AZfileThroughMakeShadowGivesTheShadowDisplaysPicture) {
  const fs::path dir = testDir();
  const std::string direct = (dir / "direct.shad").string(), made = (dir / "made.tex").string();
  auto a = renderFile(writeFile(dir / "a.rib", twoPassScene(direct, "shadow", 128, direct)));
  auto b = renderFile(writeFile(dir / "b.rib", twoPassScene(made, "zfile", 128, made)));
  ASSERT_EQ(a.frames.size(), 2u);
  ASSERT_EQ(b.frames.size(), 2u) << ::testing::PrintToString(b.messages);
  EXPECT_TRUE(b.messages.empty()) << ::testing::PrintToString(b.messages);
  EXPECT_EQ(a.frames[1].rgba, b.frames[1].rgba);
  EXPECT_LT(rgbAt(b.frames[1], kShadowX, kShadowY).x, 0.01f);
}

TEST(ShadowMaps, MakeShadowRefusesWhatIsNotADepthMap) {
  const fs::path dir = testDir();
  const std::string picture = testing::writeImage("plain.tif", 8, 8, [](int, int) { return Vec3f{1, 1, 1}; });
  // A file of requests alone is a frame of nothing: its display goes to the test's folder.
  const std::string display = "Display \"" + (dir / "empty.tif").string() + "\" \"file\" \"rgba\"\n";
  auto r = renderFile(writeFile(dir / "make.rib", display + "MakeShadow \"" + picture + "\" \"" + (dir / "out.shad").string() + "\"\n"));
  EXPECT_TRUE(testing::anyMessage(r.messages, "make.rib:2: MakeShadow")) << ::testing::PrintToString(r.messages);
  EXPECT_TRUE(testing::anyMessage(r.messages, "not a depth map")) << ::testing::PrintToString(r.messages);
  auto missing = renderFile(writeFile(dir / "missing.rib", display + "MakeShadow \"nowhere.zfile\" \"out.shad\"\n"));
  EXPECT_TRUE(testing::anyMessage(missing.messages, "cannot make shadow map \"out.shad\" from \"nowhere.zfile\""))
      << ::testing::PrintToString(missing.messages);
}

// A float map of w x h, depth z everywhere, with the matrices of a square frame seen by the
// orthographic camera at the origin looking down +z over [-1, 1]^2 (when `matrices`).
std::string writeMap(const fs::path& path, int w, int h, float z, bool matrices = true) {
  OIIO::ImageSpec spec(w, h, 1, OIIO::TypeDesc::FLOAT);
  if (matrices) {
    const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    spec.attribute("worldtocamera", OIIO::TypeMatrix44, identity);
    spec.attribute("worldtoscreen", OIIO::TypeMatrix44, identity);
  }
  std::vector<float> depth(size_t(w) * size_t(h), z);
  auto out = OIIO::ImageOutput::create("tiff");
  EXPECT_TRUE(out && out->open(path.string(), spec));
  out->write_image(OIIO::TypeDesc::FLOAT, depth.data());
  out->close();
  return path.string();
}

// Each bad map: a warning naming the file and the LightSource's line, the light unshadowed,
// the frame rendered.
TEST(ShadowMaps, ABadMapWarnsAndLeavesTheLightUnshadowed) {
  const fs::path dir = testDir();
  const std::string garbage = writeFile(dir / "garbage.shad", "not an image at all\n").string();
  const std::string wrongSize = writeMap(dir / "wide.shad", 64, 32, 1);
  const std::string plain = writeMap(dir / "plain.shad", 16, 16, 1, false);
  const std::string missing = (dir / "missing.shad").string();
  auto reference = renderFile(writeFile(dir / "none.rib", twoPassScene((dir / "unused.shad").string(), "shadow", 32, "")));
  ASSERT_EQ(reference.frames.size(), 2u);
  struct Case {
    std::string file, why;
  };
  for (const Case& c : {Case{missing, "cannot be read"}, Case{garbage, "cannot be read"},
                        Case{wrongSize, "is 64x32 but its matrices project onto a picture of aspect 1"},
                        Case{plain, "is not a depth map"}}) {
    // Frame 1 writes its own map elsewhere; frame 2 reads the bad one.
    const std::string rib = twoPassScene((dir / "unused.shad").string(), "shadow", 32, c.file);
    auto r = renderFile(writeFile(dir / "bad.rib", rib));
    ASSERT_EQ(r.frames.size(), 2u) << c.file;
    const auto line = std::count(rib.begin(), rib.begin() + std::ptrdiff_t(rib.find("LightSource")), '\n') + 1;
    const std::string expected = "bad.rib:" + std::to_string(line) + ": shadow: warning: shader \"shadowspot\": shadow map \"" + c.file + "\" " + c.why;
    EXPECT_TRUE(testing::anyMessage(r.messages, expected)) << expected << "\n" << ::testing::PrintToString(r.messages);
    EXPECT_TRUE(testing::anyMessage(r.messages, "the light is unshadowed"));
    EXPECT_EQ(r.frames[1].rgba, reference.frames[1].rgba) << c.file;
  }
}

// The lookup itself, over a map whose surfaces are all at depth 1 over x, y in [-1, 1].
TEST(ShadowMaps, FilterParametersAtTheirExtremesGiveFiniteFractions) {
  const fs::path dir = testDir();
  std::vector<std::string> messages;
  auto sink = [&](const rib::Diagnostic& d) { messages.push_back(d.format()); };
  ShadowMap map(writeMap(dir / "flat.shad", 32, 32, 1), sink, {}, "test");
  ASSERT_TRUE(map) << ::testing::PrintToString(messages);
  ShadowFilter f;
  EXPECT_EQ(map.occlusion(Vec3f{0, 0, 2}, f), 1.f);    // behind the surfaces
  EXPECT_EQ(map.occlusion(Vec3f{0, 0, 0.5f}, f), 0.f); // in front of them
  EXPECT_EQ(map.occlusion(Vec3f{0, 0, -1}, f), 0.f);   // behind the map's camera
  EXPECT_EQ(map.occlusion(Vec3f{5, 0, 2}, f), 0.f);    // outside the map
  EXPECT_EQ(map.occlusion(Vec3f{NAN, 0, 2}, f), 0.f);
  EXPECT_EQ(map.occlusion(Vec3f{0, INFINITY, 2}, f), 0.f);
  f.bias = 0;
  EXPECT_EQ(map.occlusion(Vec3f{0, 0, 1}, f), 0.f);  // on the surface: not behind it
  EXPECT_EQ(map.occlusion(Vec3f{0, 0, 1.0001f}, f), 1.f);
  f.bias = 2;  // more than the point lies behind: lit
  EXPECT_EQ(map.occlusion(Vec3f{0, 0, 2}, f), 0.f);
  f.bias = NAN;  // read as 0
  EXPECT_EQ(map.occlusion(Vec3f{0, 0, 2}, f), 1.f);
  f = {};
  for (int samples : {0, -5, 1}) {
    f.samples = samples;  // at least one comparison
    EXPECT_EQ(map.occlusion(Vec3f{0, 0, 2}, f), 1.f) << samples;
  }
  // A blur of the whole map or more: a footprint as large as the map, all of it behind.
  f = {};
  f.samples = 256;
  for (float blur : {1.f, 1e30f, INFINITY, NAN, -1.f}) {
    f.blur = blur;
    const float v = map.occlusion(Vec3f{0, 0, 2}, f);
    EXPECT_TRUE(v >= 0 && v <= 1) << blur << ": " << v;
    EXPECT_GT(v, 0.85f) << blur;
  }
  f = {};
  f.swidth = f.twidth = 1e30f;
  const float wide = map.occlusion(Vec3f{0, 0, 2}, f);
  EXPECT_TRUE(wide >= 0 && wide <= 1);
  // The same point gets the same answer (no state between lookups).
  f = {};
  f.blur = 0.3f;
  EXPECT_EQ(map.occlusion(Vec3f{0.9f, 0, 2}, f), map.occlusion(Vec3f{0.9f, 0, 2}, f));
  // The quadrilateral form: a footprint over the map's edge sees part of it.
  f = {};
  f.samples = 64;
  const float edge = map.occlusion(std::array<Vec3f, 4>{Vec3f{0.5f, -0.2f, 2}, Vec3f{1.5f, -0.2f, 2}, Vec3f{1.5f, 0.2f, 2}, Vec3f{0.5f, 0.2f, 2}}, f);
  EXPECT_GT(edge, 0.3f);
  EXPECT_LT(edge, 0.7f);
}

// A scene's extreme shadow() arguments through the shading language: no NaN reaches a pixel.
TEST(ShadowMaps, ExtremeArgumentsInASceneKeepPixelsFinite) {
  const fs::path dir = testDir();
  const std::string map = (dir / "spot.shad").string();
  for (const std::string light : {"\"bias\" 0", "\"blur\" 1e30", "\"samples\" 0", "\"samples\" -3", "\"width\" 1e38",
                                  "\"bias\" 1e30", "\"blur\" -1"}) {
    auto r = renderFile(writeFile(dir / "x.rib", twoPassScene(map, "shadow", 64, map, light)));
    ASSERT_EQ(r.frames.size(), 2u) << light;
    for (float v : r.frames[1].rgba) ASSERT_TRUE(std::isfinite(v)) << light;
    EXPECT_GT(rgbAt(r.frames[1], kLitX, kLitY).x, 0.05f) << light;  // the light still lights
  }
}

// The same two-pass scene rendered by Pixie 2.2.6 (its own map from its own first frame, this
// project's shadowspot.sl compiled by its sdrc, for the bias parameter Pixie's lacks).
TEST(ShadowMaps, ATwoPassSceneShadowsAsPixieRendersIt) {
  const fs::path dir = testDir();
  auto pixie = ribfarm::test::PixiePeer::find(dir);
  if (!pixie) GTEST_SKIP() << "no Pixie under " RIBFARM_SHARED_DIR "/peers";
  fs::copy_file(fs::path(RIBFARM_SOURCE_DIR) / "shaders" / "shadowspot.sl", dir / "shadowspot.sl", fs::copy_options::overwrite_existing);
  ASSERT_TRUE(pixie->compile(dir / "shadowspot.sl"));
  // Relative names: Pixie renders in its folder; ours gets the absolute one.
  std::string pixieRib = twoPassScene("spot.shad", "shadow", 512, "spot.shad");
  writeFile(dir / "pixie.rib", pixieRib);
  auto [status, output] = pixie->render(dir / "pixie.rib");
  ASSERT_EQ(status, 0) << output;
  auto in = OIIO::ImageInput::open((dir / "spot.shad.lit.tif").string());
  ASSERT_TRUE(in) << output;
  RenderedImage theirs;
  theirs.fullWidth = theirs.width = in->spec().width;
  theirs.fullHeight = theirs.height = in->spec().height;
  ASSERT_EQ(in->spec().nchannels, 4);
  theirs.rgba.resize(size_t(theirs.width) * size_t(theirs.height) * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, theirs.rgba.data()));
  const std::string map = (dir / "ours.shad").string();
  auto ours = renderFile(writeFile(dir / "ours.rib", twoPassScene(map, "shadow", 512, map)));
  ASSERT_EQ(ours.frames.size(), 2u);
  const double db = rgbPeakSignalToNoise(ours.frames[1], theirs);
  std::printf("[   PSNR   ] shadow map scene against Pixie: %.1f dB\n", db);
  EXPECT_GT(db, 31.0);  // measured 33.6-34.0 dB: the sphere's silhouette, the light pool's noise
  EXPECT_LT(rgbAt(theirs, kShadowX, kShadowY).x, 0.02f);  // Pixie's shadow is where ours is
}

}  // namespace
}  // namespace ribfarm::shading
