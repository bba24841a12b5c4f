// The real scenes in shared/ribs/ribtools, read whole. Expected counts were taken from the
// files by hand (requests outside comments).
#include <gtest/gtest.h>

#include <set>

#include "tests/state/StateHarness.h"
#include "tests/support/SharedFiles.h"

namespace ribfarm::state {
namespace {

struct RealScene {
  const char* file;
  size_t primitives;
  size_t lights;
  const char* readerError = nullptr;  // the one error a file is known to have
};

class RealRib : public ::testing::TestWithParam<RealScene> {
 protected:
  void SetUp() override { RIBFARM_SKIP_WITHOUT_SHARED("ribs/ribtools"); }
};

std::vector<std::shared_ptr<const FrameScene>> readScene(const std::string& file, std::vector<std::string>& messages) {
  std::vector<std::shared_ptr<const FrameScene>> frames;
  GraphicsState state([&](std::shared_ptr<const FrameScene> f) { frames.push_back(f); },
                      [&](const rib::Diagnostic& d) {
                        if (d.severity >= rib::Severity::Error) messages.push_back(d.format());
                      });
  state.readFile(std::string(RIBFARM_SHARED_DIR) + "/ribs/ribtools/" + file);
  for (std::string& m : messages) m.erase(0, m.rfind('/', m.find(':')) + 1);  // the file name only
  return frames;
}

TEST_P(RealRib, YieldsOneFrameWithEveryPrimitive) {
  std::vector<std::string> messages;
  auto frames = readScene(GetParam().file, messages);
  if (GetParam().readerError) EXPECT_EQ(messages, std::vector<std::string>{GetParam().readerError});
  else EXPECT_TRUE(messages.empty()) << messages.front();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0]->primitives.size(), GetParam().primitives);
  EXPECT_EQ(frames[0]->lights.size(), GetParam().lights);
}

INSTANTIATE_TEST_SUITE_P(RibTools, RealRib,
                         ::testing::Values(RealScene{"Pixar.rib", 8, 0}, RealScene{"SimpleMug.rib", 7, 0},
                                           RealScene{"Bag.rib", 24, 2}, RealScene{"Chair.rib", 15, 0},
                                           RealScene{"Elephant.rib", 128, 3}, RealScene{"uteapot.rib", 32, 4, "uteapot.rib:1: unknown request 'set'"},
                                           RealScene{"Enterprise_ncc1701d.rib", 1197, 2},
                                           RealScene{"LightsTests/SphereDistantRGBLights.rib", 1, 3},
                                           RealScene{"LightsTests/SpheresSpecular.rib", 9, 1},
                                           RealScene{"SpacesTests/SpacesTestCamera.rib", 9, 0},
                                           RealScene{"ValuesTests/spheres_N.rib", 9, 0}),
                         [](const ::testing::TestParamInfo<RealScene>& param) {
                           std::string name = param.param.file;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(RealRibDetails, PixarTransformsAndCamera) {
  RIBFARM_SKIP_WITHOUT_SHARED("ribs/ribtools");
  std::vector<std::string> messages;
  auto frames = readScene("Pixar.rib", messages);
  ASSERT_EQ(frames.size(), 1u);
  const FrameScene& f = *frames[0];
  EXPECT_FALSE(f.explicitFrame);
  EXPECT_EQ(f.options.xResolution, 512);
  EXPECT_EQ(f.options.projection.name, "perspective");
  // The Transform before WorldBegin: its last row is the translation.
  EXPECT_NEAR(f.worldToCamera.first()(3, 2), 4.459978, 1e-6);
  // The first Cylinder: Translate 0 0 -0.5 inside Translate -1.5 0 0 inside Scale .8.
  const Primitive& cylinder = f.primitives.at(0);
  EXPECT_EQ(cylinder.request.id, rib::RequestId::Cylinder);
  Point3 origin = cylinder.objectToWorld.first().transformPoint({0, 0, 0});
  EXPECT_NEAR(origin.x, -1.2, 1e-6);
  EXPECT_NEAR(origin.y, 0, 1e-6);
  EXPECT_NEAR(origin.z, -0.4, 1e-6);
  // No attribute changes in the file: every primitive shares one snapshot.
  for (const Primitive& p : f.primitives) EXPECT_EQ(p.attributes, f.primitives[0].attributes);
}

TEST(RealRibDetails, EnterpriseFrameAndReferences) {
  RIBFARM_SKIP_WITHOUT_SHARED("ribs/ribtools");
  std::vector<std::string> messages;
  auto frames = readScene("Enterprise_ncc1701d.rib", messages);
  ASSERT_EQ(frames.size(), 1u);
  const FrameScene& f = *frames[0];
  EXPECT_TRUE(f.explicitFrame);
  EXPECT_EQ(f.frameNumber, 0);
  EXPECT_EQ(f.options.displays.at(0).name, "ncc1701d.tiff");
  EXPECT_EQ(f.options.xResolution, 560);
  EXPECT_EQ(f.references.shaders.count("Global_Distant"), 1u);
  // 49 Color requests make snapshots; far fewer than 1197 primitives.
  std::set<const Attributes*> distinct;
  for (const Primitive& p : f.primitives) distinct.insert(p.attributes.get());
  EXPECT_LE(distinct.size(), 50u);
  EXPECT_GT(distinct.size(), 1u);
}

}  // namespace
}  // namespace ribfarm::state
