// A short, low-resolution thesis animation rendered with ribrender: it renders without
// errors, and the sun's shadows appear where the geometry puts them.
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tests/thesis/ThesisTestSupport.h"

namespace ribfarm::thesis::test {
namespace {

constexpr int kWidth = 150, kHeight = 100;

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;
  float luminance(int x, int y) const {
    const float* p = &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3];
    return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
  }
};

Image readImage(const std::string& path) {
  Image image;
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    ADD_FAILURE() << OIIO::geterror();
    return image;
  }
  image.width = in->spec().width;
  image.height = in->spec().height;
  image.rgb.resize(size_t(image.width) * size_t(image.height) * 3);
  EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, image.rgb.data()));
  return image;
}

// Where a world point lands in the frame: the frame's camera, its field of view, and the
// screen window of its aspect ratio.
std::pair<int, int> rasterOf(const std::vector<rib::Request>& frame, state::Point3 world) {
  state::Point3 c = worldToCamera(frame).transformPoint(world);
  const rib::Request* projection = find(frame, rib::RequestId::Projection);
  double fov = projection->param("fov")->floats()->at(0);
  double scale = 1 / std::tan(fov * std::numbers::pi / 360);
  double aspect = double(kWidth) / kHeight;
  double sx = c.x / c.z * scale, sy = c.y / c.z * scale;
  return {int((sx + aspect) / (2 * aspect) * kWidth), int((1 - sy) / 2 * kHeight)};
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ThesisRenderTest : public ThesisTest {};

TEST_F(ThesisRenderTest, ThreeFramesRenderWithShadows) {
  // Without clouds: their volume marching is the shading benchmark's business, not this test's.
  SceneSummary s = write({.frames = 3, .clouds = false, .width = kWidth, .height = kHeight});
  // The same animation without shadows, as the control.
  std::string rib = slurp(s.animationPath);
  std::string noShadows = rib;
  for (size_t at; (at = noShadows.find("Attribute \"light\" \"uniform string shadows\" [\"on\"]")) != std::string::npos;) {
    noShadows.erase(at, std::string("Attribute \"light\" \"uniform string shadows\" [\"on\"]").size());
  }
  for (size_t at = 0; (at = noShadows.find("\"thesis.", at)) != std::string::npos; at += 9) noShadows.replace(at, 8, "\"control.");
  ASSERT_NE(noShadows, rib);
  std::ofstream((dir_ / "control.rib").string()) << noShadows;

  std::string ribrender = RIBFARM_BINARY_DIR "/renderer/ribrender/ribrender -o '" + (dir_ / "frames").string() + "' ";
  auto [status, text] = runShell(ribrender + "'" + s.animationPath + "'");
  ASSERT_EQ(status, 0) << text;
  EXPECT_EQ(text.find("error"), std::string::npos) << text;
  for (int frame = 1; frame <= 3; ++frame) {
    Image image = readImage((dir_ / "frames" / ("thesis.000" + std::to_string(frame) + ".tif")).string());
    EXPECT_EQ(image.width, kWidth);
    EXPECT_EQ(image.height, kHeight);
  }
  if (text.find("unknown light shader \"luzdia\"") != std::string::npos) {
    GTEST_SKIP() << "ribrender has no luzdia light shader yet: the sun is off, so no shadows to check";
  }
  auto [controlStatus, controlText] = runShell(ribrender + "'" + (dir_ / "control.rib").string() + "'");
  ASSERT_EQ(controlStatus, 0) << controlText;

  // Sunrise (frame 1): the sun low in the east (+x) throws the corner pyramid at (85, -35)
  // a long shadow west across the plaza (floor at z = 0.6); a little further south the
  // plaza is in the open.
  auto frames = framesOf(readRib(s.animationPath));
  auto [shadedX, shadedY] = rasterOf(frames.at(0), {40, -35, 0.6});
  auto [openX, openY] = rasterOf(frames.at(0), {40, -54, 0.6});
  Image lit = readImage((dir_ / "frames" / "thesis.0001.tif").string());
  Image control = readImage((dir_ / "frames" / "control.0001.tif").string());
  ASSERT_GE(std::min({shadedX, shadedY, openX, openY}), 0);
  ASSERT_LT(std::max(shadedX, openX), kWidth);
  ASSERT_LT(std::max(shadedY, openY), kHeight);
  // Without shadows both points are the same lit plaza...
  EXPECT_NEAR(control.luminance(shadedX, shadedY), control.luminance(openX, openY), 0.1 * control.luminance(openX, openY));
  // ...with them, the one behind the pyramid is in its shadow and the other is not.
  EXPECT_LT(lit.luminance(shadedX, shadedY), 0.7f * lit.luminance(openX, openY));
  EXPECT_NEAR(lit.luminance(openX, openY), control.luminance(openX, openY), 1e-4);

  // Shadows everywhere only darken, and a good part of the ground is in one at sunrise.
  int darker = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      EXPECT_LE(lit.luminance(x, y), control.luminance(x, y) + 1e-4) << x << "," << y;
      if (lit.luminance(x, y) < 0.8f * control.luminance(x, y)) ++darker;
    }
  }
  EXPECT_GT(darker, kWidth * kHeight / 50);
}

}  // namespace
}  // namespace ribfarm::thesis::test
