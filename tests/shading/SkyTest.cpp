// The thesis shaders under their thesis names: the sky (cielo, cielo_trapecio) at noon and at
// sunset under luzdia, the clouds (nubes), the brick wall (ladrillo) and the blue marble
// (marmol_azul).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

using testing::keepRender;
using testing::orthographicScene;
using testing::rgbAt;
using testing::RenderedImage;

constexpr int kWidth = 200, kHeight = 150;

// The thesis set-up: z up, the camera 1 above the ground looking along +y (fov 90, so the top
// row looks 37 degrees up and the middle row at the horizon), the sky dome Sphere 2000 2000 0
// 360 with the atmosphere bound where shader space is centred on the camera, casts_shadows
// "none"; the sun luzdia with shadows; a ground plane. Without the ground the dome is a whole
// sphere, so the lower half of the frame looks down through the air.
std::string sky(const std::string& sun, const std::string& atmosphere, const std::string& extra = "", bool ground = true) {
  return "Format " + std::to_string(kWidth) + " " + std::to_string(kHeight) +
         " 1\nProjection \"perspective\" \"fov\" 90\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\n"
         "ConcatTransform [1 0 0 0 0 0 1 0 0 1 0 0 0 -1 0 1]\nWorldBegin\n"
         "Attribute \"light\" \"shadows\" [\"on\"]\n" + sun +
         "AttributeBegin\nAttribute \"render\" \"string casts_shadows\" [\"none\"]\nColor [0.2 0.2 0.2]\n"
         "Surface \"constant\"\nTranslate 0 0 1\n" + atmosphere + "Translate 0 0 -1\n" +
         (ground ? "Sphere 2000 2000 0 360\n" : "Sphere 2000 -2000 2000 360\n") + "AttributeEnd\n" + extra +
         (ground ? "Color [0.4 0.35 0.3]\nSurface \"matte\"\nPolygon \"P\" [-300 -300 0 300 -300 0 300 300 0 -300 300 0]\n" : "") +
         "WorldEnd\n";
}

const std::string kNoon = "LightSource \"luzdia\" 1 \"point sol\" [0 0 -1] \"lightcolor\" [1 1 1]\n";
const std::string kSunset = "LightSource \"luzdia\" 1 \"point sol\" [0 -1 -0.08] \"lightcolor\" [1 0.45 0.15]\n";
const std::string kCielo = "Atmosphere \"cielo\" \"float densidad\" 50 \"float decremento\" 200\n";

float share(Vec3f c, int channel) { return c[channel] / (c.x + c.y + c.z); }

TEST(ThesisSky, BluerAtTheZenithThanAtTheHorizonAtNoon) {
  auto im = testing::renderOne(sky(kNoon, kCielo));
  keepRender(im, "sky_noon");
  Vec3f up = rgbAt(im, kWidth / 2, 2), horizon = rgbAt(im, kWidth / 2, kHeight / 2 - 4);
  EXPECT_GT(share(up, 2), share(horizon, 2) + 0.1f);
  EXPECT_GT(up.z, up.x);
}

TEST(ThesisSky, RedderAtTheHorizonAtSunset) {
  auto noon = testing::renderOne(sky(kNoon, kCielo));
  auto sunset = testing::renderOne(sky(kSunset, kCielo));
  keepRender(sunset, "sky_sunset");
  Vec3f up = rgbAt(sunset, kWidth / 2, 2), horizon = rgbAt(sunset, kWidth / 2, kHeight / 2 - 4);
  EXPECT_GT(share(horizon, 0), share(up, 0) + 0.1f);
  EXPECT_GT(share(horizon, 0), share(rgbAt(noon, kWidth / 2, kHeight / 2 - 4), 0) + 0.1f);
}

TEST(ThesisSky, TrapezoidSkyIsBlueAndItsSamplesAboveEveryCasterTraceNoShadowRays) {
  const std::string trapecio =
      "Atmosphere \"cielo_trapecio\" \"float densidad\" 50 \"float decremento\" 200 \"float iniciointegral\" 0 \"float finintegral\" 20 "
      "\"float k\" 70 \"float incrementomax\" 0.5 \"float incrementomin\" 0.001\n";
  auto frames = render::testing::scenes(sky(kNoon, trapecio));
  ASSERT_EQ(frames.size(), 1u);
  render::RenderStats stats;
  auto im = render::renderFrame(*frames[0], {}, {}, &stats);
  ASSERT_TRUE(im);
  keepRender(*im, "sky_trapecio_noon");
  Vec3f up = rgbAt(*im, kWidth / 2, 2);
  EXPECT_GT(up.z, up.x);
  // Only the ground (the lower half of the frame) sends shadow rays: every march sample of
  // the sky lies above the ground plane, the only caster.
  EXPECT_LE(stats.shadowRays, uint64_t(kWidth) * (kHeight / 2 + 1));
  EXPECT_GT(stats.shadowRays, 0u);
}

TEST(ThesisSky, TrapezoidReusesTheSunOnlyWhereItsShadowIsCertifiedClear) {
  // The sun behind the camera, 45 degrees up; a slab behind and above the camera shadows the
  // first metre or so of the march (the dense air), the rest is lit. MarchLight reuses one
  // light evaluation only inside a tube the casters' grid certifies clear; a pointlight of
  // intensity 0 (not the same at every point) turns the reuse off and adds exactly 0, so both
  // renders must agree bit for bit, and the shadow must show against a render without the slab.
  const std::string trapecio =
      "Atmosphere \"cielo_trapecio\" \"float densidad\" 50 \"float decremento\" 200 \"float finintegral\" 20 "
      "\"float k\" 70 \"float incrementomax\" 0.5 \"float incrementomin\" 0.001\n";
  const std::string sun = "LightSource \"luzdia\" 1 \"point sol\" [0 1 -1] \"lightcolor\" [1 1 1]\n";
  const std::string off = "LightSource \"pointlight\" 2 \"intensity\" 0 \"from\" [0 0 5]\n";
  const std::string slab = "Polygon \"P\" [-3 -1.5 2 3 -1.5 2 3 -0.5 2 -3 -0.5 2]\n";
  auto reused = testing::renderOne(sky(sun, trapecio, slab));
  auto evaluated = testing::renderOne(sky(sun + off, trapecio, slab));
  auto open = testing::renderOne(sky(sun, trapecio));
  int shadowed = 0;
  for (int y = 0; y < kHeight / 2 - 1; ++y)
    for (int x = 0; x < kWidth; ++x) {
      Vec3f a = rgbAt(reused, x, y), b = rgbAt(evaluated, x, y);
      ASSERT_EQ(a, b) << x << " " << y;
      if (std::fabs(a.z - rgbAt(open, x, y).z) > 1e-3f) ++shadowed;
    }
  EXPECT_GT(shadowed, kWidth * kHeight / 8);  // the slab's shadow in the air shows in the sky
}

// cielo_trapecio ends its march where no later sample can change a bit of the result (the
// empty air above, on a ray going up). Its pixels against the listing's march to te, sample by
// sample: the same source with that stop taken out, run by the same runtime (and the listing
// as printed, ../shared/thesis/shaders, where it is there). Under a slab's shadow, with the
// dome's steps and the listing's defaults, air thinning, thickening and uniform with altitude,
// no air, and rays going down into the air (no ground).
TEST(ThesisSky, TrapezoidMarchStopsOnlyWhereTheListingsLaterSamplesAddNothing) {
  std::ifstream file(RIBFARM_SOURCE_DIR "/shaders/thesis/cielo_trapecio.sl");
  std::string source((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  auto replaceOnce = [&](const std::string& from, const std::string& to) {
    const size_t at = source.find(from);
    ASSERT_NE(at, std::string::npos) << "cielo_trapecio.sl has no \"" << from << "\"";
    source.replace(at, from.size(), to);
  };
  replaceOnce("while (t <= te && dtau != vacio)", "while (t <= te)");
  replaceOnce("volume cielo_trapecio(", "volume cielo_trapecio_hasta_te(");
  const std::string search = testing::scratchShaders({{"cielo_trapecio_hasta_te", source}});
  const std::string printed = RIBFARM_SHARED_DIR "/thesis/shaders/cielo_trapecio.sl";
  const bool havePrinted = std::filesystem::exists(printed);
  if (havePrinted) std::filesystem::copy_file(printed, testing::scratchDir() / "cielo_trapecio_impreso.sl",
                                              std::filesystem::copy_options::overwrite_existing);
  const std::string sun = "LightSource \"luzdia\" 1 \"point sol\" [0 1 -1] \"lightcolor\" [1 1 1]\n";
  const std::string slab = "Polygon \"P\" [-3 -1.5 2 3 -1.5 2 3 -0.5 2 -3 -0.5 2]\n";
  struct Case {
    const char* name;
    std::string parameters;
    bool ground = true;
    float eye = 0;  // the eye's altitude in shader space
  };
  const Case cases[] = {
      {"dome", "\"float densidad\" 50 \"float decremento\" 200 \"float finintegral\" 20 \"float k\" 70 "
               "\"float incrementomax\" 0.5 \"float incrementomin\" 0.001"},
      {"listing steps", "\"float densidad\" 50 \"float decremento\" 200"},
      {"listing defaults", ""},
      {"thickening upward", "\"float decremento\" -2 \"float finintegral\" 1"},
      {"uniform", "\"float decremento\" 0 \"float finintegral\" 1"},
      {"no air", "\"float densidad\" 0"},
      {"looking down", "\"float densidad\" 50 \"float decremento\" 200 \"float finintegral\" 2", false},
      {"from above the air", "\"float densidad\" 50 \"float decremento\" 200 \"float finintegral\" 2", false, 0.8f},
      {"up into air thickening", "\"float densidad\" 50 \"float decremento\" -200 \"float finintegral\" 2", true, -0.8f},
  };
  auto differing = [](const RenderedImage& a, const RenderedImage& b) {
    if (a.rgba.size() != b.rgba.size() || a.rgba.empty()) return -1;
    int n = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) n += std::bit_cast<uint32_t>(a.rgba[i]) != std::bit_cast<uint32_t>(b.rgba[i]);
    return n;
  };
  // The frame at 64 x 48, for a short test: the same rays in coarser steps.
  auto small = [](std::string rib) {
    return rib.replace(rib.find("Format"), std::string("Format 200 150").size(), "Format 64 48");
  };
  for (const Case& c : cases) {
    auto scene = [&](const char* shader) {
      const std::string below = "Translate 0 0 " + std::to_string(-c.eye) + "\n", back = "Translate 0 0 " + std::to_string(c.eye) + "\n";
      return search + small(sky(sun, below + "Atmosphere \"" + shader + "\" " + c.parameters + "\n" + back, slab, c.ground));
    };
    std::vector<std::string> messages;
    const RenderedImage stopped = testing::renderOne(scene("cielo_trapecio"), {}, &messages);
    const RenderedImage marched = testing::renderOne(scene("cielo_trapecio_hasta_te"), {}, &messages);
    EXPECT_TRUE(messages.empty()) << c.name << ": " << messages.front();
    EXPECT_EQ(differing(stopped, marched), 0) << c.name;
    if (havePrinted) EXPECT_EQ(differing(stopped, testing::renderOne(scene("cielo_trapecio_impreso"))), 0) << c.name << " (as printed)";
  }
  // The air is there: the sky is lit, and the slab's shadow in the air shows in it.
  const std::string dome = "Atmosphere \"cielo_trapecio\" " + cases[0].parameters + "\n";
  const RenderedImage shadowed = testing::renderOne(small(sky(sun, dome, slab))), open = testing::renderOne(small(sky(sun, dome)));
  EXPECT_GT(testing::luminance(rgbAt(open, 32, 2)), 0.05f);
  EXPECT_GT(differing(shadowed, open), 64 * 48 / 8);
}

TEST(ThesisSky, AnUnknownModelWarnsAndTheListingIsUsed) {
  std::vector<std::string> messages;
  auto listing = testing::renderOne(sky(kNoon, kCielo));
  auto unknown = testing::renderOne(sky(kNoon, "Atmosphere \"cielo\" \"float densidad\" 50 \"float decremento\" 200 \"string model\" \"magic\"\n"), {}, &messages);
  EXPECT_TRUE(testing::anyMessage(messages, "unknown model \"magic\"")) << ::testing::PrintToString(messages);
  EXPECT_EQ(listing.rgba, unknown.rgba);
}

TEST(ThesisSky, ExactModelHasNoSeamAtTheHorizon) {
  // Rows just above and below the horizontal ray through the dome differ smoothly under the
  // exact model; the listing's jump at |zd| = 1e-9 is the atmosphere library's to show.
  auto exact = testing::renderOne(sky(kNoon, "Atmosphere \"cielo\" \"float densidad\" 50 \"float decremento\" 200 \"string model\" \"exact\"\n"));
  keepRender(exact, "sky_noon_exact");
  for (int y = 2; y < kHeight / 2 - 1; ++y) {
    Vec3f a = rgbAt(exact, kWidth / 2, y), b = rgbAt(exact, kWidth / 2, y + 1);
    EXPECT_LT(std::fabs(a.z - b.z), 0.05f) << y;
    EXPECT_TRUE(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z));
  }
}

TEST(ThesisSky, CorrectedModelsAgreeAndStayInRange) {
  auto render = [](const std::string& model) {
    return testing::renderOne(sky(kNoon, "Atmosphere \"cielo\" \"float densidad\" 50 \"float decremento\" 200 " + model + "\n"));
  };
  auto exact = render("\"string model\" \"exact\"");
  auto quadrature = render("\"string model\" \"quadrature\" \"float tolerance\" 1e-5");
  auto gauss = render("\"string model\" \"gauss\" \"float gausspoints\" 64");
  auto radial = render("\"string model\" \"radial\" \"float planetradius\" 100");
  keepRender(radial, "sky_noon_radial");
  for (const auto* im : {&exact, &quadrature, &gauss, &radial})
    for (float v : im->rgba) {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, 0.f);
      ASSERT_LE(v, 1.001f);
    }
  for (int y = 0; y < kHeight / 2 - 1; ++y)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(testing::pixel(quadrature, kWidth / 2, y, c), testing::pixel(exact, kWidth / 2, y, c), 1e-3) << y;
  Vec3f up = rgbAt(radial, kWidth / 2, 2);
  EXPECT_GT(up.z, up.x);
}

TEST(ThesisSky, NegativeDensityIsAnErrorAndNoAtmosphere) {
  std::vector<std::string> messages;
  auto im = testing::renderOne(sky(kNoon, "Atmosphere \"cielo\" \"float densidad\" -5\n"), {}, &messages);
  EXPECT_TRUE(testing::anyMessage(messages, "Atmosphere: shader \"cielo\" (shaders/thesis/cielo.sl): parameter \"densidad\" is negative"))
      << ::testing::PrintToString(messages);
  EXPECT_NEAR(rgbAt(im, kWidth / 2, 2).x, 0.2f, 1e-6);  // the dome's own colour
}

TEST(ThesisClouds, BrighterOnTheSunSide) {
  // A cloud sphere ahead and above, the sun low on the right (+x): the cloud's right half is lit
  // through less of the cloud than its left half.
  const std::string cloud =
      "AttributeBegin\nAttribute \"render\" \"string casts_shadows\" [\"none\"]\nTranslate 0 40 12\n"
      "Surface \"nubes\" \"string model\" \"chord\" \"float incremento\" 0.5 \"float incrementosombra\" 1 \"float freqnoise\" 0.25 "
      "\"float densidadopacidad\" 8 \"float densidadluz\" 8 \"float densidadsombra\" 8\nSphere 10 -10 10 360\nAttributeEnd\n";
  const std::string sideSun = "LightSource \"luzdia\" 1 \"point sol\" [-1 0 -0.3] \"lightcolor\" [1 1 1]\n";
  auto im = testing::renderOne(sky(sideSun, kCielo, cloud));
  auto bare = testing::renderOne(sky(sideSun, kCielo));
  keepRender(im, "clouds");
  // The cloud's screen box: centre column 100, row 75 - 75 * 11/40, radius about 75 * 10/40.
  int cy = int(75 - 75 * 11.f / 40), r = int(75 * 10.f / 40);
  double left = 0, right = 0;
  int changed = 0;
  for (int y = cy - r / 2; y <= cy + r / 2; ++y)
    for (int dx = 2; dx < r - 2; ++dx) {
      left += testing::luminance(rgbAt(im, 100 - dx, y));
      right += testing::luminance(rgbAt(im, 100 + dx, y));
      changed += rgbAt(im, 100 + dx, y) == rgbAt(bare, 100 + dx, y) ? 0 : 1;
    }
  EXPECT_GT(changed, 0);  // the cloud is there
  EXPECT_GT(right, left * 1.1);
}

TEST(ThesisClouds, ReusedSunlightIsTheEvaluatedOneAndShadowsStillFall) {
  // nubes takes each march sample's lights from MarchLight, which reuses one evaluation only
  // where the casters' grid certifies the shadow ray clear; a pointlight of intensity 0 (not
  // the same at every point) turns the reuse off and adds exactly 0. With the listing's
  // defaults the cloud's own shadow marches take their shortcut too. Both renders must agree
  // bit for bit, and a slab between the sun and the cloud must still shadow part of it.
  const std::string cloud =
      "AttributeBegin\nAttribute \"render\" \"string casts_shadows\" [\"none\"]\nTranslate 0 40 12\n"
      "Surface \"nubes\" \"float incremento\" 0.5\nSphere 10 -10 10 360\nAttributeEnd\n";
  const std::string slab = "Polygon \"P\" [15 25 2 15 45 2 15 45 12 15 25 12]\n";
  const std::string sideSun = "LightSource \"luzdia\" 1 \"point sol\" [-1 0 -0.3] \"lightcolor\" [1 1 1]\n";
  const std::string off = "LightSource \"pointlight\" 2 \"intensity\" 0 \"from\" [0 0 5]\n";
  auto reused = testing::renderOne(sky(sideSun, kCielo, cloud + slab));
  auto evaluated = testing::renderOne(sky(sideSun + off, kCielo, cloud + slab));
  auto open = testing::renderOne(sky(sideSun, kCielo, cloud));
  ASSERT_EQ(reused.rgba, evaluated.rgba);
  int cy = int(75 - 75 * 11.f / 40), r = int(75 * 10.f / 40), shadowed = 0;
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = 100 - r; x <= 100 + r; ++x) shadowed += rgbAt(reused, x, y) == rgbAt(open, x, y) ? 0 : 1;
  EXPECT_GT(shadowed, 0);
}

TEST(ThesisClouds, FrontFacesAreTransparent) {
  // In the listing only the back face marches: with no density (freqnoise far out, contrast
  // 7.28) the sphere shows what lies behind it.
  auto im = testing::renderOne(orthographicScene(
      20, 20, "",
      "Surface \"nubes\" \"float densidadopacidad\" 0 \"float densidadluz\" 0\nSphere 1 -1 1 360\n"
      "Color [1 0 0]\nSurface \"constant\"\nPolygon \"P\" [-4 -4 3 4 -4 3 4 4 3 -4 4 3]\n"));
  EXPECT_NEAR(rgbAt(im, 10, 10).x, 1.f, 1e-5);
}

TEST(ThesisSurfaces, LadrilloLaysBricksWithMortarBetween) {
  // s, t over the frame: bricks 0.25 x 0.08 with mortar 0.01; ambient light only.
  auto im = testing::renderOne(orthographicScene(
      200, 200, "",
      "LightSource \"ambientlight\" 1\nSurface \"ladrillo\"\nPolygon \"P\" [-2 2 0 2 2 0 2 -2 0 -2 -2 0] \"st\" [0 0 1 0 1 1 0 1]\n"));
  keepRender(im, "ladrillo");
  // Pixel (x, y) covers s in [x, x + 1] / 200, t in [y, y + 1] / 200.
  auto at = [&](float s, float t) { return rgbAt(im, int(s * 200), int(t * 200)); };
  Vec3f brick = at(0.1f, 0.04f), mortar = at(0.1f, 0.0895f);  // in the first row, and between rows
  EXPECT_NEAR(brick.x, 0.5f, 1e-4);
  EXPECT_NEAR(brick.y, 0.15f, 1e-4);
  EXPECT_NEAR(mortar.y, 0.5f, 1e-4);
  // Joints of the first row at s = 0.26 k; the second row is shifted by half a brick.
  EXPECT_NEAR(at(0.26f, 0.04f).y, 0.5f, 1e-4);
  EXPECT_NEAR(at(0.13f, 0.04f).y, 0.15f, 1e-4);
  EXPECT_NEAR(at(0.13f, 0.13f).y, 0.5f, 1e-4);
}

TEST(ThesisSurfaces, MarmolAzulIsBlue) {
  auto im = testing::renderOne(orthographicScene(
      100, 100, "",
      "LightSource \"ambientlight\" 1 \"intensity\" 0.3\nLightSource \"distantlight\" 1 \"from\" [-1 1 -1] \"to\" [0 0 0]\n"
      "Surface \"marmol_azul\"\nSphere 1.8 -1.8 1.8 360\n"));
  keepRender(im, "marmol_azul");
  int blue = 0, covered = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      if (testing::pixel(im, x, y, 3) < 1) continue;
      ++covered;
      Vec3f c = rgbAt(im, x, y);
      blue += c.z > c.x && c.z > c.y ? 1 : 0;
    }
  EXPECT_GT(covered, 5000);
  EXPECT_GT(blue, covered * 9 / 10);
}

}  // namespace
}  // namespace ribfarm::shading
