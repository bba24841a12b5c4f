// The standard shaders in the shading language (shaders/*.sl) against the same shaders written
// in C++: the same scene, lit by the four standard lights, rendered with each. The .sl
// shaders compute the same operations in the same order, so the pixels are identical.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "renderer/image/ImageDifference.h"
#include "tests/support/reference/ReferenceShaders.h"
#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::slexec {
namespace {

using image::RenderedImage;

std::string scene(const std::string& lights, const std::string& attributes) {
  return "Format 96 72 1\nPixelSamples 2 2\nProjection \"perspective\" \"fov\" 40\nTranslate 0 0 5\nWorldBegin\n" + lights +
         "AttributeBegin\nColor [0.9 0.5 0.3]\n" + attributes + "Sphere 1 -1 1 360\nAttributeEnd\n"
         "AttributeBegin\nTranslate 0 -1 0\nRotate 90 1 0 0\nSurface \"matte\"\nDisk 0 4 360\nAttributeEnd\nWorldEnd\n";
}

const std::string kLights =
    "LightSource \"ambientlight\" 1 \"intensity\" 0.1\n"
    "LightSource \"distantlight\" 2 \"intensity\" 0.8 \"from\" [0 0 0] \"to\" [1 -1 1]\n"
    "LightSource \"pointlight\" 3 \"intensity\" 6 \"from\" [-2 2 -2]\n"
    "LightSource \"spotlight\" 4 \"intensity\" 12 \"from\" [2 3 -1] \"to\" [0 0 0] \"coneangle\" 0.4\n";

const std::string kAreaLight =
    "AttributeBegin\nAttribute \"light\" \"integer nsamples\" [4]\nAttribute \"light\" \"shadows\" [\"on\"]\n"
    "AreaLightSource \"arealight\" 9 \"intensity\" 8\nTranslate 0 3 0\nRotate 90 1 0 0\nDisk 0 1 360\nAttributeEnd\n"
    "Illuminate 9 1\n";

struct Pair {
  RenderedImage native, language;
  std::vector<std::string> messages;
};

// The C++ reference shaders, and the .sl ones found along `shaderPath`, each camera sample
// shaded (C++ shaders do not run in batches, so they never share a shading cell).
Pair renderBoth(const std::string& rib, const std::string& shaderPath) {
  Pair p;
  render::RenderSettings reference;
  reference.shaders = &shading::referenceShaders();
  const std::string& everySample = render::testing::kEverySampleShaded;
  p.native = render::testing::renderOne(everySample + rib, reference);
  const std::string path = "Option \"searchpath\" \"shader\" [\"" + shaderPath + "\"]\n";
  p.language = render::testing::renderOne(everySample + path + rib, {}, &p.messages);
  return p;
}

struct Case {
  const char* name;
  std::string attributes;
  double minimumPsnr;  // infinity: bit-identical
  std::string lights = kLights;
  bool dome = false;  // the attributes go on a sky dome over a ground (the thesis set-up)
};

// The thesis set-up, small: z up, the camera 1 above a ground, the dome of radius 2000 under
// `attributes` (its atmosphere), the sun among `lights`.
std::string domeScene(const std::string& lights, const std::string& attributes) {
  return "Format 64 48 1\nProjection \"perspective\" \"fov\" 70\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\n"
         "ConcatTransform [1 0 0 0 0 0 1 0 0 1 0 0 0 -1 0 1]\nWorldBegin\n" + lights +
         "AttributeBegin\nAttribute \"render\" \"string casts_shadows\" [\"none\"]\nColor [0.2 0.2 0.2]\n" + attributes +
         "Sphere 2000 2000 0 360\nAttributeEnd\nSurface \"matte\"\n"
         "Polygon \"P\" [-300 -300 0 300 -300 0 300 300 0 -300 300 0]\nWorldEnd\n";
}

class StandardShaders : public ::testing::TestWithParam<Case> {};

// The brightest channel of the image: a lit scene is not black.
float brightest(const RenderedImage& image) {
  float most = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) most = std::max({most, image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]});
  return most;
}

TEST_P(StandardShaders, RenderAsTheirCppCounterparts) {
  const Case& c = GetParam();
  Pair p = renderBoth(scene(c.lights, c.attributes), RIBFARM_SOURCE_DIR "/shaders");
  EXPECT_TRUE(p.messages.empty()) << p.messages.front();
  EXPECT_GT(brightest(p.language), 0.05f) << c.name;
  double db = image::peakSignalToNoise(p.native, p.language);
  std::cout << "[   PSNR   ] " << c.name << ": " << db << " dB\n";
  EXPECT_GE(db, c.minimumPsnr) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Surfaces, StandardShaders,
    ::testing::Values(
        Case{"plastic", "Surface \"plastic\" \"roughness\" 0.2 \"Ks\" 0.6\n", INFINITY},
        Case{"matte", "Surface \"matte\" \"Kd\" 0.8\n", INFINITY},
        Case{"metal", "Surface \"metal\" \"roughness\" 0.15\n", INFINITY},
        Case{"shinymetal", "Surface \"shinymetal\" \"texturename\" \"raytrace\" \"Kr\" 0.5\n", INFINITY},
        Case{"constant", "Surface \"constant\"\n", INFINITY},
        Case{"defaultsurface", "Surface \"defaultsurface\"\n", INFINITY},
        // The same rays to the last bits of their directions (refract() and fresnel() round
        // their products in their own order).
        Case{"glass", "Surface \"glass\" \"float eta\" 1.4\n", 140},
        Case{"fog", "Surface \"plastic\"\nAtmosphere \"fog\" \"distance\" 6 \"background\" [0.2 0.3 0.4]\n", INFINITY},
        Case{"depthcue", "Surface \"matte\"\nAtmosphere \"depthcue\" \"mindistance\" 0.3 \"maxdistance\" 0.9\n", INFINITY},
        Case{"broadsolar", "Surface \"plastic\"\n", INFINITY,
             "LightSource \"broadsolar\" 1 \"from\" [0 0 0] \"to\" [0 -1 1] \"coneangle\" 0.5\n"},
        // A disk light above the view with shadows: the points of a batch draw their samples
        // on it as one point at a time does.
        Case{"arealight", "Surface \"plastic\"\n", INFINITY, kAreaLight},
        Case{"shadowedpointlight", "Surface \"matte\"\n", INFINITY,
             "Attribute \"light\" \"shadows\" [\"on\"]\nLightSource \"pointlight\" 1 \"intensity\" 6 \"from\" [-2 2 -2]\n"}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// A case's scene rendered with the C++ shaders and with the .sl ones along `path`: the same
// pixels (or within the case's PSNR), with no message.
void expectAsCpp(const Case& c, const std::string& path) {
  Pair p = renderBoth(c.dome ? domeScene(c.lights, c.attributes) : scene(c.lights, c.attributes), path);
  EXPECT_TRUE(p.messages.empty()) << p.messages.front();
  EXPECT_GT(brightest(p.language), 0.05f) << c.name;
  double db = image::peakSignalToNoise(p.native, p.language);
  std::cout << "[   PSNR   ] " << c.name << ": " << db << " dB\n";
  EXPECT_GE(db, c.minimumPsnr) << c.name;
}

// The thesis shaders as printed in its listings (../shared/thesis/shaders), and as the project
// has them (shaders/thesis), against their C++ transcriptions: the sun (luzdia), the brick
// and marble surfaces and the two skies on a dome. The clouds (nubes) are the project's only:
// their loops as printed never end (the runtime stops them after RuntimeTest's turn limit).
class ThesisListings : public ::testing::TestWithParam<Case> {};
class ThesisShaders : public ::testing::TestWithParam<Case> {};

TEST_P(ThesisListings, RenderAsTheirCppTranscriptions) {
  const std::string listings = RIBFARM_SHARED_DIR "/thesis/shaders";
  if (!std::filesystem::exists(listings)) GTEST_SKIP() << "no " << listings;
  expectAsCpp(GetParam(), listings + ":" RIBFARM_SOURCE_DIR "/shaders");
}

TEST_P(ThesisShaders, RenderAsTheirCppTranscriptions) {
  expectAsCpp(GetParam(), RIBFARM_SOURCE_DIR "/shaders/thesis:" RIBFARM_SOURCE_DIR "/shaders");
}

const std::string kSun = "LightSource \"luzdia\" 1 \"point sol\" [0.3 -0.5 1]\nLightSource \"ambientlight\" 2 \"intensity\" 0.1\n";
const std::string kSkySun = "LightSource \"luzdia\" 1 \"point sol\" [0.3 0.5 -1]\n";
const std::string kSky = "Surface \"constant\"\nAtmosphere \"cielo\" \"float densidad\" 50 \"float decremento\" 200";

const auto kThesisCases = ::testing::Values(
    Case{"ladrillo", "Surface \"ladrillo\"\n", INFINITY, kSun}, Case{"marmol_azul", "Surface \"marmol_azul\"\n", INFINITY, kSun},
    Case{"cielo", kSky + "\n", INFINITY, kSkySun, true},
    Case{"cielo_trapecio",
         "Surface \"constant\"\nAtmosphere \"cielo_trapecio\" \"float densidad\" 50 \"float decremento\" 200 \"float finintegral\" 20\n",
         INFINITY, kSkySun, true});
const auto caseName = [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); };

INSTANTIATE_TEST_SUITE_P(AsPrinted, ThesisListings, kThesisCases, caseName);
INSTANTIATE_TEST_SUITE_P(AsPrinted, ThesisShaders, kThesisCases, caseName);
// The clouds, with a longer step than the listing's 0.1 to keep the test short, and marched
// over the sphere's chord.
INSTANTIATE_TEST_SUITE_P(
    Clouds, ThesisShaders,
    ::testing::Values(Case{"nubes", "Surface \"nubes\" \"float incremento\" 0.5 \"point movimiento\" [0.3 0.1 0.2]\n", INFINITY, kSun},
                      // The chord's ends from the light's direction normalised, where the C++
                      // scales it by the light's distance first: the last bits differ.
                      Case{"chord", "Surface \"nubes\" \"string model\" \"chord\"\n", 88, kSun}),
    caseName);
// The corrected optical depths behind cielo's "model" (skyopticaldepth).
INSTANTIATE_TEST_SUITE_P(
    SkyModels, ThesisShaders,
    ::testing::Values(Case{"exact", kSky + " \"string model\" \"exact\"\n", INFINITY, kSkySun, true},
                      Case{"quadrature", kSky + " \"string model\" \"quadrature\" \"float tolerance\" 1e-5\n", INFINITY, kSkySun, true},
                      Case{"gauss", kSky + " \"string model\" \"gauss\" \"float gausspoints\" 6\n", INFINITY, kSkySun, true},
                      Case{"radial", kSky + " \"string model\" \"radial\" \"float planetradius\" 50\n", INFINITY, kSkySun, true},
                      Case{"longerray", kSky + " \"string model\" \"exact\" \"float te\" 40\n", INFINITY, kSkySun, true}),
    caseName);

}  // namespace
}  // namespace ribfarm::slexec

namespace ribfarm::slexec {
namespace {

// A folder of shaders written by a test, removed with it; search() names it for a RIB.
struct ScratchShaders {
  std::filesystem::path dir;
  explicit ScratchShaders(const std::string& name)
      : dir(std::filesystem::temp_directory_path() / ("slexec-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~ScratchShaders() { std::filesystem::remove_all(dir); }
  void write(const std::string& file, const std::string& source) const { std::ofstream(dir / file) << source; }
  std::string search() const { return "Option \"searchpath\" \"shader\" [\"" + dir.string() + "\"]\n"; }
};

// One pixel, looking up from below at the floor point (0, -1, 0): the floor (shaded by
// `floor`, the rest of its RIB) and `world` above it; the pixel's colour, with no message.
std::array<float, 3> lookingUpAt(const ScratchShaders& shaders, const std::string& floor, const std::string& world) {
  const std::string rib = shaders.search() +
                          "Format 1 1 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                          "ScreenWindow -0.01 0.01 -0.01 0.01\nRotate 90 1 0 0\nTranslate 0 5 0\nWorldBegin\nSides 2\n"
                          "AttributeBegin\n" + floor + "AttributeEnd\n" + world + "WorldEnd\n";
  std::vector<std::string> messages;
  const RenderedImage image = render::testing::renderOne(rib, {}, &messages);
  EXPECT_TRUE(messages.empty()) << messages.front();
  if (image.rgba.empty()) return {-1, -1, -1};
  return {image.rgba[0], image.rgba[1], image.rgba[2]};
}

// visibility() and transmission() trace the shadow ray a shadowed light's C++ evaluation
// traces: a point light that multiplies by them casts the shadows of pointlight with
// Attribute "light" "shadows" "on" (the same rays; the products differ in their last bits).
TEST(RayTracedLights, VisibilityCastsTheShadowsOfAShadowedLight) {
  const ScratchShaders shaders("visibility");
  for (const char* call : {"visibility", "transmission"})
    shaders.write(std::string(call) + "point.sl", std::string("light ") + call +
                                                      "point(float intensity = 1; point from = point \"shader\" (0, 0, 0)) {\n"
                                                      "  illuminate(from) Cl = " + call + "(Ps, from) * intensity / (L . L); }\n");
  const std::string light = " 1 \"intensity\" 6 \"from\" [-2 2 -2]\n";
  const RenderedImage native =
      render::testing::renderOne(scene("Attribute \"light\" \"shadows\" [\"on\"]\nLightSource \"pointlight\"" + light, "Surface \"matte\"\n"));
  for (const char* name : {"visibilitypoint", "transmissionpoint"}) {
    std::vector<std::string> messages;
    const RenderedImage traced = render::testing::renderOne(
        shaders.search() + scene(std::string("LightSource \"") + name + "\"" + light, "Surface \"matte\"\n"), {}, &messages);
    EXPECT_TRUE(messages.empty()) << messages.front();
    EXPECT_GT(image::peakSignalToNoise(native, traced), 90) << name;
  }
  const RenderedImage unshadowed = render::testing::renderOne(scene("LightSource \"pointlight\"" + light, "Surface \"matte\"\n"));
  EXPECT_LT(image::peakSignalToNoise(native, unshadowed), 60);  // the scene has a shadow to find
}

// occlusion() against its closed form: from a point on a floor, a sphere of radius R whose
// centre is d straight above hides sin^2 of its half-angle, (R / d)^2, of the cosine-weighted
// hemisphere; an open floor hides nothing. 1024 rays: the estimate's deviation is about 0.01.
TEST(RayTracing, OcclusionUnderASphereIsItsCosineWeightedSolidAngle) {
  const ScratchShaders shaders("occlusion");
  shaders.write("occ.sl", "surface occ() { Ci = occlusion(P, normal(0, 1, 0), 1024); Oi = 1; }\n");
  auto occlusionBelow = [&](const std::string& above) {
    return lookingUpAt(shaders, "Surface \"occ\"\nPolygon \"P\" [-50 -1 -50 50 -1 -50 50 -1 50 -50 -1 50]\n", above)[0];
  };
  EXPECT_EQ(occlusionBelow(""), 0);
  EXPECT_NEAR(occlusionBelow("Translate 0 0.5 0\nSphere 0.5 -0.5 0.5 360\n"), 1.0 / 9, 0.04);   // d = 1.5
  EXPECT_NEAR(occlusionBelow("Translate 0 2 0\nSphere 0.5 -0.5 0.5 360\n"), 1.0 / 36, 0.02);    // d = 3
}

// indirectdiffuse() inside a closed box whose walls show 0.5 everywhere: every ray about the
// floor's normal sees 0.5, so the cosine-weighted mean is 0.5 exactly; an open sky is black.
TEST(RayTracing, IndirectDiffuseIsTheMeanOfWhatTheHemisphereSees) {
  const ScratchShaders shaders("indirect");
  shaders.write("ind.sl", "surface ind() { Ci = indirectdiffuse(P, normal(0, 1, 0), 64); Oi = 1; }\n");
  const std::string floor = "Surface \"ind\"\nPolygon \"P\" [-2 -1 -2 2 -1 -2 2 -1 2 -2 -1 2]\n";
  const std::string walls =
      "Color [0.5 0.5 0.5]\nSurface \"constant\"\n"
      "Polygon \"P\" [-2 1 -2 2 1 -2 2 1 2 -2 1 2]\n"
      "Polygon \"P\" [-2 -1 -2 2 -1 -2 2 1 -2 -2 1 -2]\nPolygon \"P\" [-2 -1 2 2 -1 2 2 1 2 -2 1 2]\n"
      "Polygon \"P\" [-2 -1 -2 -2 -1 2 -2 1 2 -2 1 -2]\nPolygon \"P\" [2 -1 -2 2 -1 2 2 1 2 2 1 -2]\n";
  const std::array<float, 3> inside = lookingUpAt(shaders, floor, walls);
  EXPECT_FLOAT_EQ(inside[0], 0.5f);
  EXPECT_FLOAT_EQ(inside[2], 0.5f);
  EXPECT_EQ(lookingUpAt(shaders, floor, "")[1], 0);
}

}  // namespace
}  // namespace ribfarm::slexec
