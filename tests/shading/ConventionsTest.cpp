// The conventions the standard shaders rest on, each as BMRT and PRMan draw it (the table in
// docs/shaders/README.md): the highlight's exponent, the default surface, faceforward's
// reference normal, Sides, which lights ambient() and diffuse() count, distantlight's default
// direction, and the default Exposure and Quantize of 8-bit output.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "renderer/shading/Illuminance.h"
#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

using testing::orthographicScene;
using testing::rgbAt;

const std::string kHeadOn = "LightSource \"distantlight\" 1 \"from\" [0 0 -1] \"to\" [0 0 0]\n";

// N.V at the centre of pixel (x, y) of a unit sphere filling the middle of an orthographic
// square frame of `size` pixels over [-2, 2]: the sphere's normal faces the camera by sqrt(1 - r^2).
float facingAt(int x, int y, int size) {
  float sx = (float(x) + 0.5f) / float(size) * 4 - 2, sy = (float(y) + 0.5f) / float(size) * 4 - 2;
  float r2 = sx * sx + sy * sy;
  return r2 < 1 ? std::sqrt(1 - r2) : -1;
}

TEST(Conventions, HighlightExponentIsEightOverRoughness) {
  // Light and view both along +z: H = V, so a pixel's highlight is (N.V)^exponent.
  const int size = 200;
  auto im = testing::renderOne(orthographicScene(
      size, size, "PixelSamples 2 2\n",
      kHeadOn + "Surface \"plastic\" \"Ka\" 0 \"Kd\" 0 \"Ks\" 1 \"roughness\" 0.1\nSphere 1 -1 1 360\n"));
  std::vector<float> exponents;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      float d = facingAt(x, y, size), v = rgbAt(im, x, y).x;
      if (d > 0.3f && d < 0.995f && v > 1e-3f) exponents.push_back(std::log(v) / std::log(d));
    }
  ASSERT_GT(exponents.size(), 1000u);
  std::nth_element(exponents.begin(), exponents.begin() + long(exponents.size() / 2), exponents.end());
  // 8 / 0.1 as BMRT and PRMan; RISpec's text would give 10 and Pixie 100.
  EXPECT_NEAR(exponents[exponents.size() / 2], 80.f, 1.5f);
}

TEST(Conventions, SpecularBrdfStaysFiniteAndInTheUnitRangeOnExtremeInputs) {
  const Vec3f N{0, 0, -1}, V{0, 0, -1};
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const Vec3f lights[] = {{0, 0, -1}, {0, 0, -1e30f}, {0, 0, -1e-30f}, {0.3f, 0, -1}, {0, 0, 1}, {1, 0, 0}, {}};
  for (float roughness : {0.1f, 0.f, -1.f, 1e-30f, 1e-7f, 1e30f, nan, inf, -inf})
    for (Vec3f L : lights) {
      float f = specularbrdf(L, N, V, roughness);
      EXPECT_TRUE(std::isfinite(f) && f >= 0 && f <= 1) << "roughness " << roughness << " L " << L.x << " " << L.z << ": " << f;
    }
  // A mirror-sharp highlight (roughness 0) is lit exactly along the half vector and nowhere else.
  EXPECT_EQ(specularbrdf({0, 0, -1}, N, V, 0), 1.f);
  EXPECT_EQ(specularbrdf({0.1f, 0, -1}, N, V, 0), 0.f);
  // Light from behind the surface: N.H < 0 gives nothing.
  EXPECT_EQ(specularbrdf({0, 0, 1}, N, {0.6f, 0, -0.8f}, 0.1f), 0.f);
}

TEST(Conventions, DefaultSurfaceIsKaPlusKdTimesTheSquaredFacingRatio) {
  // No Surface and no light: Pixar's defaultsurface, 0.2 + 0.8 (N.I)^2.
  const int size = 400;
  auto im = testing::renderOne(orthographicScene(size, size, "", "Sphere 1 -1 1 360\n"));
  int checked = 0;
  for (int y = 0; y < size; y += 7)
    for (int x = 0; x < size; x += 7) {
      float d = facingAt(x, y, size);
      if (d < 0.2f || d > 0.98f) continue;
      // One jittered sample a pixel (0.01 units): (N.I)^2 moves by at most 2 r 0.005 within it.
      EXPECT_NEAR(rgbAt(im, x, y).x, 0.2f + 0.8f * d * d, 0.01f) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 400);
}

TEST(Conventions, FaceforwardJudgesTheSideByTheGeometricNormal) {
  // A square facing the camera whose shading normal tips away from it (N.I > 0). RISpec's
  // faceforward(N, I) turns N by Ng, which faces the camera: N is kept, so the head-on light
  // is behind it and matte is black. Judged by N itself, N would flip and be lit 0.8.
  const std::string tipped = "\"N\" [0 0.6 0.8 0 0.6 0.8 0 0.6 0.8 0 0.6 0.8]";
  auto im = testing::renderOne(orthographicScene(
      8, 8, "", kHeadOn + "Surface \"matte\" \"Ka\" 0\nPolygon \"P\" [-4 -4 0 -4 4 0 4 4 0 4 -4 0] " + tipped + "\n"));
  EXPECT_EQ(rgbAt(im, 4, 4).x, 0.f);
  EXPECT_EQ(im.rgba[(4 * 8 + 4) * 4 + 3], 1.f);  // the square is there
}

TEST(Conventions, SidesOneHidesBackFacesAndSidesTwoShadesThemFacingTheViewer) {
  // Two squares whose normals point away from the camera (counter-clockwise seen from it), the
  // left one Sides 1, the right one Sides 2, under a head-on light.
  auto im = testing::renderOne(orthographicScene(
      16, 8, "",
      kHeadOn + "Surface \"matte\" \"Ka\" 0\n"
                "AttributeBegin\nSides 1\nPolygon \"P\" [-1.8 -0.8 0 -0.2 -0.8 0 -0.2 0.8 0 -1.8 0.8 0]\nAttributeEnd\n"
                "AttributeBegin\nSides 2\nPolygon \"P\" [0.2 -0.8 0 1.8 -0.8 0 1.8 0.8 0 0.2 0.8 0]\nAttributeEnd\n"));
  EXPECT_EQ(im.rgba[(4 * 16 + 4) * 4 + 3], 0.f);  // Sides 1 from behind: not seen
  EXPECT_NEAR(rgbAt(im, 12, 4).x, 1.f, 1e-5);     // Sides 2: Nf faces the viewer, lit head on
}

TEST(Conventions, AmbientCountsOnlyAmbientLightsAndDiffuseNoneOfThem) {
  // Two ambient lights (0.1 + 0.2) and a distant light at 60 degrees (cos 0.5): matte with Ka 1,
  // Kd 0 sees only the ambient sum; with Ka 0, Kd 1 only the distant light's cosine.
  const std::string lights =
      "LightSource \"ambientlight\" 1 \"intensity\" 0.1\nLightSource \"ambientlight\" 2 \"intensity\" 0.2\n"
      "LightSource \"distantlight\" 3 \"from\" [0 0 0] \"to\" [0.8660254 0 0.5]\n";
  const std::string square = "Polygon \"P\" [-4 -4 0 -4 4 0 4 4 0 4 -4 0]\n";
  auto ambientOnly = testing::renderOne(orthographicScene(8, 8, "", lights + "Surface \"matte\" \"Ka\" 1 \"Kd\" 0\n" + square));
  auto diffuseOnly = testing::renderOne(orthographicScene(8, 8, "", lights + "Surface \"matte\" \"Ka\" 0 \"Kd\" 1\n" + square));
  EXPECT_NEAR(rgbAt(ambientOnly, 4, 4).x, 0.3f, 1e-5);
  EXPECT_NEAR(rgbAt(diffuseOnly, 4, 4).x, 0.5f, 1e-5);
}

TEST(Conventions, DistantLightDefaultsShineAlongShaderSpacePlusZ) {
  // "from" (0,0,0) "to" (0,0,1) in the light's shader space: with world space only moved from
  // the camera's, straight along the view, so a square facing the camera is lit head on; the
  // same light under a rotation of 180 degrees about y shines back toward the camera.
  const std::string square = "Surface \"matte\" \"Ka\" 0\nPolygon \"P\" [-4 -4 0 -4 4 0 4 4 0 4 -4 0]\n";
  auto ahead = testing::renderOne(
      "Format 8 8 1\nProjection \"orthographic\"\nTranslate 0 0 5\nWorldBegin\nLightSource \"distantlight\" 1\n" + square +
      "WorldEnd\n");
  auto turned = testing::renderOne(
      "Format 8 8 1\nProjection \"orthographic\"\nTranslate 0 0 5\nWorldBegin\nTransformBegin\nRotate 180 0 1 0\n"
      "LightSource \"distantlight\" 1\nTransformEnd\n" + square + "WorldEnd\n");
  EXPECT_NEAR(rgbAt(ahead, 4, 4).x, 1.f, 1e-5);
  EXPECT_EQ(rgbAt(turned, 4, 4).x, 0.f);
}

TEST(Conventions, EightBitOutputIsLinearRoundedWithUnbiasedDither) {
  // No Exposure or Quantize given: gain 1, gamma 1 (no sRGB curve), Quantize "rgba" 255 0 255
  // 0.5. A constant 0.25 becomes 63.75: only 63 or 64, a quarter and three quarters of the
  // pixels (the dither is uniform over [-0.5, 0.5] before rounding), so the mean stays 63.75.
  auto written = testing::renderToDisplays(orthographicScene(
      64, 64, "Display \"quantized.tif\" \"file\" \"rgb\"\n",
      "Surface \"constant\"\nColor [0.25 0.5 1]\nPolygon \"P\" [-4 -4 0 -4 4 0 4 4 0 4 -4 0]\n"));
  ASSERT_EQ(written.size(), 1u);
  OIIO::ImageBuf file(written[0]);
  ASSERT_EQ(file.spec().format, OIIO::TypeDesc::UINT8);
  std::vector<uint8_t> px(64 * 64 * 3);
  ASSERT_TRUE(file.get_pixels(file.roi(), OIIO::TypeDesc::UINT8, px.data()));
  int low = 0, high = 0;
  double sum = 0;
  for (size_t i = 0; i < px.size(); i += 3) {
    low += px[i] == 63;
    high += px[i] == 64;
    sum += px[i];
    EXPECT_TRUE(px[i + 1] == 127 || px[i + 1] == 128);  // 127.5
    EXPECT_EQ(px[i + 2], 255);                          // 255.5 clamps to max
  }
  EXPECT_EQ(low + high, 64 * 64);
  EXPECT_NEAR(sum / (64 * 64), 63.75, 0.05);
}

}  // namespace
}  // namespace ribfarm::shading
