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

#include "PixiePeer.h"
#include "support/SharedFiles.h"
#include "ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

namespace fs = std::filesystem;
using testing::PixiePeer;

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
double psnr(const render::RenderedImage& ours, const FloatImage& theirs) {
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

// Shaders of the shared Aqsis set, from their .sl sources on both sides: compiled here by the
// shading-language runtime and by Pixie's sdrc, the same scene rendered by each. Printed per
// shader; the floor is a few dB under what was measured (2026-12-20): plastic 46.2, matte
// 51.1, metal 43.6 (Pixie's 10/roughness), show_st 48.5, show_N 26.1, uvtest 46.9, pointlight
// 49.1, spotlight 46.6, fog 48.1.
struct SharedShader {
  const char* file;   // under ../shared/sl/aqsis
  std::string world;  // what the scene binds
  double floor;       // dB
};

class SharedShadersAgainstPixie : public PixieComparison, public ::testing::WithParamInterface<SharedShader> {};

TEST_P(SharedShadersAgainstPixie, AgreeFromTheirSources) {
  const SharedShader& c = GetParam();
  // The scene's other shaders come from the set too: on its search path Pixie finds no others.
  for (const std::string& file : {std::string(c.file), std::string("surface/matte.sl"), std::string("light/ambientlight.sl"),
                                 std::string("light/distantlight.sl")}) {
    const fs::path source = ribfarm::test::sharedFile("sl/aqsis/" + file);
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

INSTANTIATE_TEST_SUITE_P(
    Aqsis, SharedShadersAgainstPixie,
    ::testing::Values(
        SharedShader{"surface/plastic.sl", kSharedLights + "Color [0.8 0.3 0.1]\nSurface \"plastic\"\n" + kSphere + kFloor, 43},
        SharedShader{"surface/matte.sl", kSharedLights + "Color [0.8 0.3 0.1]\nSurface \"matte\"\n" + kSphere + kFloor, 48},
        SharedShader{"surface/metal.sl", kSharedLights + "Color [0.9 0.7 0.3]\nSurface \"metal\"\n" + kSphere + kFloor, 40},
        SharedShader{"surface/show_st.sl", "Surface \"show_st\"\n" + kSphere, 45},
        // "current" space is world space here (BMRT) and camera space in Pixie: N's colours differ.
        SharedShader{"surface/show_N.sl", "Surface \"show_N\"\n" + kSphere, 23},
        SharedShader{"surface/uvtest.sl", kSharedLights + "Surface \"uvtest\"\n" + kSphere, 43},
        SharedShader{"light/pointlight.sl",
                     "LightSource \"pointlight\" 1 \"from\" [1 1.5 -1] \"intensity\" 3\nSurface \"matte\"\n" + kSphere + kFloor, 46},
        SharedShader{"light/spotlight.sl",
                     "LightSource \"spotlight\" 1 \"from\" [0 3 0] \"to\" [0 0 0] \"intensity\" 8 \"coneangle\" 0.5\n"
                     "Surface \"matte\"\nSphere 0.6 -0.6 0.6 360\n" + kFloor, 43},
        SharedShader{"volume/fog.sl",
                     kSharedLights + "Atmosphere \"fog\" \"distance\" 3 \"background\" [0.5 0.6 0.7]\nSurface \"matte\"\n" + kSphere + kFloor,
                     45}),
    [](const ::testing::TestParamInfo<SharedShader>& info) {
      std::string name = fs::path(info.param.file).stem().string();
      return name;
    });

}  // namespace
}  // namespace ribfarm::shading
