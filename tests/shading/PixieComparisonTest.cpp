// Each standard shader, and the four RibTools scenes a new user tries first, rendered here and
// by Pixie 2.2.6 (skipped where ../shared has no Pixie), compared by PSNR over RGB in float.
// The floors are a few dB under what was measured (Pixie's edges vary from run to run); what
// still differs is named beside each, and the conventions behind it are in
// docs/shaders/README.md.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <vector>
#include <sstream>

#include "tests/shading/ShadingTestSupport.h"
#include "tests/support/PixiePeer.h"
#include "tests/support/SharedFiles.h"

namespace ribfarm::shading {
namespace {

namespace fs = std::filesystem;
using ribfarm::test::PixiePeer;

// Pixar's defaultsurface under a name of its own: Pixie reserves "defaultsurface" for its
// built-in (Cs |N.I|), so both renderers get the squared facing ratio this way.
const char* kSquaredFacing =
    "surface squaredfacing(float Kd = .8, Ka = .2) {\n"
    "  float d = normalize(I) . normalize(N);\n"
    "  Ci = Os * Cs * (Ka + Kd * d * d);\n"
    "  Oi = Os;\n"
    "}\n";

// An image file as floats, read without OIIO's image cache (Pixie rewrites the same name).
struct FloatImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
};
std::optional<FloatImage> readImage(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return std::nullopt;
  const OIIO::ImageSpec& spec = in->spec();
  FloatImage image{spec.width, spec.height, spec.nchannels, {}};
  image.pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) return std::nullopt;
  return image;
}

// PSNR in dB over the RGB of two images of one size, values clamped to [0, 1].
double psnr(const image::RenderedImage& ours, const FloatImage& theirs) {
  if (theirs.width != ours.width || theirs.height != ours.height || theirs.channels < 3) return 0;
  double sum = 0;
  const size_t n = size_t(theirs.width) * size_t(theirs.height), nc = size_t(theirs.channels);
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 0; c < 3; ++c) {
      double d = std::clamp(double(ours.rgba[i * 4 + c]), 0.0, 1.0) - std::clamp(double(theirs.pixels[i * nc + c]), 0.0, 1.0);
      sum += d * d;
    }
  double mse = sum / (3.0 * double(n));
  return mse > 0 ? 10 * std::log10(1 / mse) : 99;
}

class PixieComparison : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::scratchDir() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
    pixie_ = PixiePeer::find(dir_);
    if (!pixie_) GTEST_SKIP() << "no Pixie under " RIBFARM_SHARED_DIR "/peers";
  }

  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }

  // The PSNR between our render of `rib` and Pixie's render of `pixieRib` (the same scene
  // unless a renderer needs it said differently), which writes `image`.
  double compare(const std::string& rib, const std::string& pixieRib, const std::string& image) {
    write("scene.rib", pixieRib);
    fs::remove(dir_ / image);
    auto [status, output] = pixie_->render(dir_ / "scene.rib");
    EXPECT_EQ(status, 0) << output;
    auto theirs = readImage(dir_ / image);
    if (!theirs) {
      ADD_FAILURE() << "Pixie wrote no " << image << ": " << output;
      return 0;
    }
    double db = psnr(testing::renderOne(rib), *theirs);
    std::printf("[   PSNR   ] %s: %.1f dB against Pixie\n", ::testing::UnitTest::GetInstance()->current_test_info()->name(), db);
    return db;
  }

  // A standard-shader scene: a sphere on a floor under a camera 20 degrees above it.
  double compareWorld(const std::string& world) {
    const std::string rib =
        "Format 160 120 1\nPixelSamples 4 4\nQuantize \"rgba\" 0 0 0 0\nProjection \"perspective\" \"fov\" 40\n"
        "Display \"pixie.tif\" \"file\" \"rgba\"\nTranslate 0 -0.3 4\nRotate -20 1 0 0\nWorldBegin\n" + world + "WorldEnd\n";
    return compare(rib, rib, "pixie.tif");
  }

  // A RibTools scene as it is, and as `edit` makes it for Pixie.
  double compareRibTools(const std::string& file, const std::string& image,
                         const std::function<std::string(std::string)>& edit = {}) {
    std::ifstream in(ribfarm::test::sharedFile("ribs/ribtools/" + file));
    EXPECT_TRUE(in) << "no " << file << " under " RIBFARM_SHARED_DIR "/ribs/ribtools";
    std::stringstream text;
    text << in.rdbuf();
    return compare(text.str(), edit ? edit(text.str()) : text.str(), image);
  }

  // Pixar's defaultsurface for Pixie, named squaredfacing and bound right after WorldBegin.
  std::string withSquaredFacing(std::string rib) {
    write("squaredfacing.sl", kSquaredFacing);
    EXPECT_TRUE(pixie_->compile(dir_ / "squaredfacing.sl"));
    auto at = rib.find("WorldBegin");
    return at == std::string::npos ? rib : rib.insert(rib.find('\n', at) + 1, "Surface \"squaredfacing\"\n");
  }

  fs::path dir_;
  std::optional<PixiePeer> pixie_;
};

const std::string kLights =
    "LightSource \"ambientlight\" 1 \"intensity\" 0.2\n"
    "LightSource \"distantlight\" 2 \"from\" [1 2 -2] \"to\" [0 0 0] \"intensity\" 0.9\n";
const std::string kSphere = "Sphere 1 -1 1 360\n";
const std::string kFloor = "AttributeBegin\nSurface \"matte\"\nPolygon \"P\" [-3 -1 -3 -3 -1 3 3 -1 3 3 -1 -3]\nAttributeEnd\n";

// Measured 50.3 dB (2026-12-20, two runs): only the edges' filtering differs.
TEST_F(PixieComparison, Constant) {
  EXPECT_GT(compareWorld("Color [0.8 0.3 0.1]\nSurface \"constant\"\n" + kSphere), 45);
}

// Measured 52.1-52.9 dB.
TEST_F(PixieComparison, MatteUnderAmbientAndDistantLights) {
  EXPECT_GT(compareWorld(kLights + "Color [0.8 0.3 0.1]\nSurface \"matte\"\n" + kSphere + kFloor), 45);
}

// Measured 46.3-46.5 dB with the default roughness 0.1 and 38.7 dB with 0.3: Pixie's highlight
// exponent is 10/roughness where BMRT's (and ours) is 8/roughness.
TEST_F(PixieComparison, PlasticHighlights) {
  EXPECT_GT(compareWorld(kLights + "Color [0.8 0.3 0.1]\nSurface \"plastic\"\n" + kSphere + kFloor), 41);
  EXPECT_GT(compareWorld(kLights + "Color [0.2 0.3 0.8]\nSurface \"plastic\" \"roughness\" 0.3 \"Ks\" 0.8\n" + kSphere + kFloor),
            35);
}

// Measured 46.1 dB (roughness 0.05): the exponent again.
TEST_F(PixieComparison, Metal) {
  EXPECT_GT(compareWorld(kLights + "Color [0.9 0.7 0.3]\nSurface \"metal\" \"roughness\" 0.05\n" + kSphere + kFloor), 40);
}

// Measured 36.8 dB: the texture filter differs where the quadrants meet.
TEST_F(PixieComparison, PaintedPlastic) {
  testing::writeImage("quadrants.tif", 64, 64, [](int x, int y) {
    return x < 32 ? (y < 32 ? Vec3f{1, 0, 0} : Vec3f{0, 0, 1}) : (y < 32 ? Vec3f{0, 1, 0} : Vec3f{1, 1, 0});
  });
  fs::copy_file(testing::scratchDir() / "quadrants.tif", dir_ / "quadrants.tif", fs::copy_options::overwrite_existing);
  const std::string texture = (dir_ / "quadrants.tif").string();
  EXPECT_GT(compareWorld(kLights + "Surface \"paintedplastic\" \"texturename\" \"" + texture +
                         "\"\nPolygon \"P\" [-1.2 1 0 1.2 1 0 1.2 -1 0 -1.2 -1 0] \"st\" [0 0 1 0 1 1 0 1]\n"),
            32);
}

// Measured 51.3-51.8 and 49.2-49.7 dB.
TEST_F(PixieComparison, PointAndSpotLights) {
  EXPECT_GT(compareWorld("LightSource \"pointlight\" 1 \"from\" [1 1.5 -1] \"intensity\" 3\nSurface \"matte\"\n" + kSphere +
                         kFloor),
            47);
  EXPECT_GT(compareWorld("LightSource \"spotlight\" 1 \"from\" [0 3 0] \"to\" [0 0 0] \"intensity\" 8 \"coneangle\" 0.5 "
                         "\"conedeltaangle\" 0.1\nSurface \"plastic\"\nSphere 0.6 -0.6 0.6 360\n" + kFloor),
            44);
}

// Measured 49.8-50.3 dB.
TEST_F(PixieComparison, Fog) {
  EXPECT_GT(compareWorld(kLights + "Atmosphere \"fog\" \"distance\" 3 \"background\" [0.5 0.6 0.7]\nColor [0.8 0.3 0.1]\n"
                                   "Surface \"matte\"\n" + kSphere + kFloor),
            45);
}

// Measured 46.2-46.3 dB: a bicubic patch's interpolated normals, faceforward judged by Ng.
TEST_F(PixieComparison, SmoothPatchUnderPlastic) {
  EXPECT_GT(compareWorld(kLights + "Surface \"plastic\"\nPatch \"bicubic\" \"P\" [-1 -1 0 -0.3 -1 1 0.3 -1 1 1 -1 0 "
                                   "-1 -0.3 1 -0.3 -0.3 2 0.3 -0.3 2 1 -0.3 1 -1 0.3 1 -0.3 0.3 2 0.3 0.3 2 1 0.3 1 "
                                   "-1 1 0 -0.3 1 1 0.3 1 1 1 1 0]\n"),
            41);
}

// Grass blades: cubic b-splines whose vertex widths taper to nothing, lit as ribbons facing
// the viewer. Measured 52.3 dB.
TEST_F(PixieComparison, TaperedCurves) {
  std::string blades;
  for (int i = 0; i < 5; ++i) {
    const float x = -1.2f + 0.6f * float(i), lean = 0.15f * float(i - 2);
    for (int k = 0; k < 6; ++k)
      blades += " " + std::to_string(x + lean * float(k * k) / 10) + " " + std::to_string(-1 + 0.4 * k) + " 0";
  }
  std::string widths;
  for (int i = 0; i < 5; ++i) widths += " 0.2 0.16 0.12 0.08 0.04 0";
  EXPECT_GT(compareWorld(kLights + "Color [0.2 0.7 0.1]\nSurface \"matte\"\nBasis \"b-spline\" 1 \"b-spline\" 1\n"
                         "Curves \"cubic\" [6 6 6 6 6] \"nonperiodic\" \"P\" [" + blades + "] \"vertex float width\" [" + widths + "]\n" +
                         kFloor),
            47);
}

// Measured 38.2 and 45.8-45.9 dB (17.9 and 26.5 with the exponent 1/roughness).
TEST_F(PixieComparison, RibToolsBagAndElephant) {
  EXPECT_GT(compareRibTools("Bag.rib", "ri.tif"), 35);
  EXPECT_GT(compareRibTools("Elephant.rib", "out.tiff"), 42);
}

// Chair and SimpleMug have no Surface and no light: the default surface is all they show.
// Against Pixie's own default (Cs |N.I|) they differ by that convention alone (29.1 and
// 27.7 dB measured); with Pixar's defaultsurface given to Pixie too they agree (41.3-41.5 and
// 45.3-45.6 dB).
TEST_F(PixieComparison, RibToolsChairAndSimpleMugUnderTheDefaultSurface) {
  auto squared = [this](std::string rib) { return withSquaredFacing(std::move(rib)); };
  EXPECT_GT(compareRibTools("Chair.rib", "ri.tif", squared), 38);
  EXPECT_GT(compareRibTools("SimpleMug.rib", "ri.tif", squared), 42);
  EXPECT_LT(compareRibTools("Chair.rib", "ri.tif"), 32);  // Pixie's default surface is another
}

// Shaders of the shared sets (the Aqsis set and Pixie's own), from their .sl sources on both
// sides: compiled here by the shading-language runtime and by Pixie's sdrc, the same scene
// rendered by each; the scene's other shaders (matte, the lights, plastic under a
// displacement) come from the same set. Printed per shader; each floor is about 3 dB under what
// was measured (2026-12-20). Two renderers agree to 40-51 dB where they compute the same thing;
// lower figures are differences of convention or of capability, named beside the case:
//  - "current" space is world space here (BMRT) and camera space in Pixie: show_N (26.1 dB)
//    colours normals, mtorDirectionalLight (14.4) takes its default direction (0,0,1) there;
//  - each renderer's cellnoise hashes cells its own way (cellnoisetest 23.5), and noise-driven
//    displacements differ in their noise too (dented 29.8, asteroid 22.6, micro_bumps 21.2);
//  - displacement is bump mapping here and true displacement in Pixie (until Step 9): the
//    silhouettes of wavy (9.0) and borg_metal (8.6) move in Pixie's only;
//  - both shade once per ShadingRate area and hold the colour over it ("constant"), Pixie on
//    its micropolygon grids and ribfarm on its screen cells: show_st's gradient (43.1 dB);
//  - glass (19.5) traces refraction through the sphere in both, with other ray depths and
//    offsets (not looked into further).
// Not compared: randgrid, expensive, SpaceTest, DPBlueMarble and pinkGranite (Pixie's sdrc
// refuses them; ribslc compiles them, CorpusTest), bumpy (Pixie fails on its empty bump map
// name), and the imagers (Pixie 2.2.6 runs none: "Imager shaders are not currently supported"; tests/slexec
// ImagerTest checks them against closed forms).
struct SharedShader {
  const char* set;    // under ../shared
  const char* file;   // under the set
  std::string world;  // what the scene binds
  double floor;       // dB
};

class SharedShadersAgainstPixie : public PixieComparison, public ::testing::WithParamInterface<SharedShader> {};

TEST_P(SharedShadersAgainstPixie, AgreeFromTheirSources) {
  const SharedShader& c = GetParam();
  const bool aqsis = std::string(c.set) == "sl/aqsis";
  // On its search path Pixie finds no other shaders: the scene's others are compiled too.
  std::vector<std::string> files = {c.file};
  for (const char* other : {"matte.sl", "ambientlight.sl", "distantlight.sl", "plastic.sl"})
    files.push_back(aqsis ? std::string(std::string(other) == "matte.sl" || std::string(other) == "plastic.sl" ? "surface/" : "light/") + other
                          : std::string(other));
  for (const std::string& file : files) {
    const fs::path source = ribfarm::test::sharedFile(std::string(c.set) + "/" + file);
    if (!fs::exists(source)) GTEST_SKIP() << "no " << source;
    fs::copy_file(source, dir_ / source.filename(), fs::copy_options::overwrite_existing);
    ASSERT_TRUE(pixie_->compile(dir_ / source.filename())) << file;
  }
  const std::string path = "Option \"searchpath\" \"shader\" [\"" + dir_.string() + "\"]\n";
  const std::string rib =
      path + "Format 120 90 1\nPixelSamples 4 4\nQuantize \"rgba\" 0 0 0 0\nProjection \"perspective\" \"fov\" 40\n"
             "Display \"pixie.tif\" \"file\" \"rgba\"\nTranslate 0 -0.3 4\nRotate -20 1 0 0\nWorldBegin\n" + c.world + "WorldEnd\n";
  EXPECT_GT(compare(rib, rib, "pixie.tif"), c.floor) << c.file;
}

const std::string kSharedLights =
    "LightSource \"ambientlight\" 1 \"intensity\" 0.2\n"
    "LightSource \"distantlight\" 2 \"from\" [1 2 -2] \"to\" [0 0 0] \"intensity\" 0.9\n";
const std::string kAmbient = "LightSource \"ambientlight\" 1 \"intensity\" 0.2\n";
const std::string kOrange = "Color [0.8 0.3 0.1]\n";
// Pixie traces shadow rays only against objects visible to them; here every object casts.
const std::string kCastsShadows = "Attribute \"visibility\" \"integer transmission\" [1]\n";

std::string surfaceScene(const std::string& name) { return kSharedLights + kOrange + "Surface \"" + name + "\"\n" + kSphere + kFloor; }
std::string displacementScene(const std::string& name) {
  return kSharedLights + "AttributeBegin\nAttribute \"displacementbound\" \"sphere\" [0.3]\n" + kOrange +
         "Surface \"plastic\"\nDisplacement \"" + name + "\"\n" + kSphere + "AttributeEnd\n" + kFloor;
}
std::string lightScene(const std::string& light) { return kAmbient + light + "Surface \"matte\"\n" + kSphere + kFloor; }

const auto sharedName = [](const ::testing::TestParamInfo<SharedShader>& info) {
  return fs::path(info.param.file).stem().string();
};

INSTANTIATE_TEST_SUITE_P(
    Aqsis, SharedShadersAgainstPixie,
    ::testing::Values(
        SharedShader{"sl/aqsis", "surface/plastic.sl", surfaceScene("plastic"), 43},
        SharedShader{"sl/aqsis", "surface/matte.sl", surfaceScene("matte"), 48},
        SharedShader{"sl/aqsis", "surface/metal.sl", kSharedLights + "Color [0.9 0.7 0.3]\nSurface \"metal\"\n" + kSphere + kFloor, 40},
        SharedShader{"sl/aqsis", "surface/constant.sl", surfaceScene("constant"), 47},
        SharedShader{"sl/aqsis", "surface/paintedplastic.sl", surfaceScene("paintedplastic"), 43},
        SharedShader{"sl/aqsis", "surface/shinymetal.sl", surfaceScene("shinymetal"), 43},
        SharedShader{"sl/aqsis", "surface/show_st.sl", "Surface \"show_st\"\n" + kSphere, 40},
        SharedShader{"sl/aqsis", "surface/show_N.sl", "Surface \"show_N\"\n" + kSphere, 23},
        SharedShader{"sl/aqsis", "surface/uvtest.sl", kSharedLights + "Surface \"uvtest\"\n" + kSphere, 43},
        SharedShader{"sl/aqsis", "surface/cellnoisetest.sl", surfaceScene("cellnoisetest"), 20},
        SharedShader{"sl/aqsis", "surface/face_plastic.sl", surfaceScene("face_plastic"), 42},
        SharedShader{"sl/aqsis", "surface/microscope.sl", surfaceScene("microscope"), 47},
        SharedShader{"sl/aqsis", "displacement/dented.sl", displacementScene("dented"), 26},
        SharedShader{"sl/aqsis", "displacement/wavy.sl", displacementScene("wavy"), 12},
        SharedShader{"sl/aqsis", "displacement/asteroid.sl", displacementScene("asteroid"), 19},
        SharedShader{"sl/aqsis", "displacement/micro_bumps.sl", displacementScene("micro_bumps"), 23},
        SharedShader{"sl/aqsis", "displacement/borg_metal.sl", displacementScene("borg_metal"), 5},
        SharedShader{"sl/aqsis", "light/pointlight.sl", lightScene("LightSource \"pointlight\" 2 \"from\" [1 1.5 -1] \"intensity\" 3\n"), 45},
        SharedShader{"sl/aqsis", "light/spotlight.sl",
                     lightScene("LightSource \"spotlight\" 2 \"from\" [0 3 0] \"to\" [0 0 0] \"intensity\" 8 \"coneangle\" 0.5\n"), 41},
        SharedShader{"sl/aqsis", "light/shadowspot.sl",
                     lightScene("LightSource \"shadowspot\" 2 \"from\" [0 3 0] \"to\" [0 0 0] \"intensity\" 8 \"coneangle\" 0.5\n"), 40},
        SharedShader{"sl/aqsis", "light/shadowpoint.sl", lightScene("LightSource \"shadowpoint\" 2 \"from\" [1 1.5 -1] \"intensity\" 3\n"), 44},
        SharedShader{"sl/aqsis", "light/shadowdistant.sl",
                     lightScene("LightSource \"shadowdistant\" 2 \"from\" [1 2 -2] \"to\" [0 0 0] \"intensity\" 0.9\n"), 42},
        SharedShader{"sl/aqsis", "volume/fog.sl",
                     kSharedLights + "Atmosphere \"fog\" \"distance\" 3 \"background\" [0.5 0.6 0.7]\nSurface \"matte\"\n" + kSphere + kFloor, 45},
        SharedShader{"sl/aqsis", "volume/depthcue.sl",
                     kSharedLights + "Atmosphere \"depthcue\" \"mindistance\" 0.4 \"maxdistance\" 0.9\nSurface \"matte\"\n" + kSphere + kFloor, 42}),
    sharedName);

const char* const kPixieSet = "peers/pixie-2.2.6/shaders";

INSTANTIATE_TEST_SUITE_P(
    Pixie, SharedShadersAgainstPixie,
    ::testing::Values(
        SharedShader{kPixieSet, "plastic.sl", surfaceScene("plastic"), 43},
        SharedShader{kPixieSet, "matte.sl", surfaceScene("matte"), 48},
        SharedShader{kPixieSet, "metal.sl", surfaceScene("metal"), 42},
        SharedShader{kPixieSet, "constant.sl", surfaceScene("constant"), 47},
        SharedShader{kPixieSet, "paintedplastic.sl", surfaceScene("paintedplastic"), 43},
        SharedShader{kPixieSet, "paintedmatte.sl", surfaceScene("paintedmatte"), 48},
        SharedShader{kPixieSet, "mirror.sl", surfaceScene("mirror"), 43},
        SharedShader{kPixieSet, "glass.sl", surfaceScene("glass"), 16},
        SharedShader{kPixieSet, "normdir.sl", surfaceScene("normdir"), 42},
        SharedShader{kPixieSet, "mtorLambert.sl", surfaceScene("mtorLambert"), 47},
        SharedShader{kPixieSet, "mtorPhong.sl", surfaceScene("mtorPhong"), 38},
        SharedShader{kPixieSet, "pointlight.sl", lightScene("LightSource \"pointlight\" 2 \"from\" [1 1.5 -1] \"intensity\" 3\n"), 45},
        SharedShader{kPixieSet, "spotlight.sl",
                     lightScene("LightSource \"spotlight\" 2 \"from\" [0 3 0] \"to\" [0 0 0] \"intensity\" 8 \"coneangle\" 0.5\n"), 41},
        SharedShader{kPixieSet, "mtorDirectionalLight.sl", lightScene("LightSource \"mtorDirectionalLight\" 2\n"), 11},
        SharedShader{kPixieSet, "shadowspot.sl",
                     lightScene("LightSource \"shadowspot\" 2 \"from\" [0 3 0] \"to\" [0 0 0] \"intensity\" 8 \"coneangle\" 0.5\n"), 41},
        // Without maps Pixie's shadowpoint calls shadow("raytrace", Ps): a traced shadow in both.
        SharedShader{kPixieSet, "shadowpoint.sl",
                     kCastsShadows + lightScene("LightSource \"shadowpoint\" 2 \"from\" [1 1.5 -1] \"intensity\" 3\n"), 42},
        SharedShader{kPixieSet, "shadowdistant.sl",
                     lightScene("LightSource \"shadowdistant\" 2 \"from\" [1 2 -2] \"to\" [0 0 0] \"intensity\" 0.9\n"), 42},
        // Pixie's visibility() lights floor points whose ray to the light meets the sphere
        // (worked by hand at pixel (10, 70)); here they are in the shadow a shadowed
        // pointlight casts too.
        SharedShader{kPixieSet, "raypoint.sl",
                     kCastsShadows + lightScene("LightSource \"raypoint\" 2 \"from\" [1 1.5 -1] \"intensity\" 3\n"), 20},
        SharedShader{kPixieSet, "raydistant.sl",
                     kCastsShadows + lightScene("LightSource \"raydistant\" 2 \"from\" [1 2 -2] \"to\" [0 0 0] \"intensity\" 0.9\n"),
                     36},
        SharedShader{kPixieSet, "fog.sl",
                     kSharedLights + "Atmosphere \"fog\" \"distance\" 3 \"background\" [0.5 0.6 0.7]\nSurface \"matte\"\n" + kSphere + kFloor, 45}),
    sharedName);

}  // namespace
}  // namespace ribfarm::shading
