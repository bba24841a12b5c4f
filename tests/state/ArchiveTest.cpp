#include <gtest/gtest.h>

#include <set>

#include <filesystem>
#include <fstream>

#include "renderer/rib/ArgumentViews.h"
#include "renderer/state/ArchiveResolver.h"
#include "tests/state/StateHarness.h"

namespace ribfarm::state {
namespace {

namespace fs = std::filesystem;
using rib::ErrorCode;
using testing::StateRun;

class ArchiveFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) /
            ("ribfarm_state_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string write(const std::string& relative, const std::string& text) {
    fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string dir(const std::string& relative) const { return (root_ / relative).string(); }

  fs::path root_;
};

TEST(SearchPaths, AmpersandExpandsToThePreviousValue) {
  SearchPaths paths;
  EXPECT_EQ(paths.get("archive"), "@");
  paths.set("archive", "/a:&");
  EXPECT_EQ(paths.get("archive"), "/a:@");
  paths.set("archive", "/b:&:/c");
  EXPECT_EQ(paths.get("archive"), "/b:/a:@:/c");
  paths.set("archive", "/only");
  EXPECT_EQ(paths.get("archive"), "/only");
  EXPECT_EQ(paths.get("shader"), "@");
}

TEST(InlineArchives, AreRecordedNotExecutedAndPlayedBack) {
  StateRun run;
  run.read(R"(ArchiveBegin "piece"
Color [1 0 0]
Sphere 1 -1 1 360
Format 10 10 1
ArchiveEnd
WorldBegin
ReadArchive "piece"
Translate 1 0 0
ReadArchive "piece"
WorldEnd
ArchiveEnd
)");
  const FrameScene& f = run.frame();
  ASSERT_EQ(f.primitives.size(), 2u);
  EXPECT_EQ(f.primitives[0].attributes->color, (std::vector<float>{1, 0, 0}));
  EXPECT_NEAR(f.primitives[1].objectToWorld.first().transformPoint({0, 0, 0}).x, 1, 1e-9);
  EXPECT_EQ(f.options.xResolution, 640);  // recorded, and refused when played inside the world
  EXPECT_EQ(run.withCode(ErrorCode::NotOptions).size(), 2u);
  EXPECT_EQ(run.withCode(ErrorCode::Nesting), (std::vector<std::string>{"test.rib:11: ArchiveEnd: ArchiveEnd without ArchiveBegin"}));
  EXPECT_EQ(f.references.archives, (std::set<std::string>{"piece"}));
}

TEST(InlineArchives, AnArchiveThatReadsItselfIsStopped) {
  StateRun run;
  run.read("ArchiveBegin \"loop\"\nSphere 1 -1 1 360\nReadArchive \"loop\"\nArchiveEnd\nWorldBegin\nReadArchive \"loop\"\nWorldEnd\n");
  EXPECT_EQ(run.frame().primitives.size(), 1u);
  EXPECT_EQ(run.errors(), (std::vector<std::string>{
                              "test.rib:3: ReadArchive: inline archive \"loop\" reads itself (inline archive \"loop\" -> "
                              "inline archive \"loop\"); not read again"}));
}

TEST_F(ArchiveFiles, RelativeNamesTryTheIncludingFilesDirectoryFirst) {
  write("scene/sub/inner.rib", "Color [0 1 0]\nSphere 1 -1 1 360\n");
  write("scene/part.rib", "Cone 1 1 360\nReadArchive \"sub/inner.rib\"\n");
  std::string scene = write("scene/main.rib", "WorldBegin\nReadArchive \"part.rib\"\nDisk 0 1 360\nWorldEnd\n");
  std::vector<std::shared_ptr<const FrameScene>> frames;
  std::vector<std::string> messages;
  GraphicsState state([&](std::shared_ptr<const FrameScene> f) { frames.push_back(f); },
                      [&](const rib::Diagnostic& d) { messages.push_back(d.format()); });
  EXPECT_TRUE(state.readFile(scene));
  EXPECT_TRUE(messages.empty()) << messages.front();
  ASSERT_EQ(frames.size(), 1u);
  const auto& prims = frames[0]->primitives;
  ASSERT_EQ(prims.size(), 3u);
  EXPECT_EQ(prims[0].request.id, rib::RequestId::Cone);
  EXPECT_EQ(prims[1].request.where.file, dir("scene/sub/inner.rib"));
  EXPECT_EQ(prims[2].attributes->color, (std::vector<float>{0, 1, 0}));  // ReadArchive does not isolate
  EXPECT_EQ(frames[0]->references.archives, (std::set<std::string>{dir("scene/part.rib"), dir("scene/sub/inner.rib")}));
}

TEST_F(ArchiveFiles, SearchPathWithAmpersandAndAt) {
  write("libA/a.rib", "Sphere 1 -1 1 360\n");
  write("libB/b.rib", "Cone 1 1 360\nReadArchive \"near.rib\"\n");
  write("libB/near.rib", "Disk 0 1 360\n");  // found through '@': the including file's directory
  StateRun run;
  run.read("Option \"searchpath\" \"string archive\" [\"" + dir("libA") + "\"]\n" +
           "Option \"searchpath\" \"string archive\" [\"/nonexistent:" + dir("libB") + ":&\"]\n" +
           "WorldBegin\nReadArchive \"a.rib\"\nReadArchive \"b.rib\"\nReadArchive \"missing.rib\"\nWorldEnd\n");
  const auto& prims = run.frame().primitives;
  ASSERT_EQ(prims.size(), 3u);
  EXPECT_EQ(prims[0].request.id, rib::RequestId::Sphere);
  EXPECT_EQ(prims[1].request.id, rib::RequestId::Cone);
  EXPECT_EQ(prims[2].request.id, rib::RequestId::Disk);
  auto missing = run.withCode(ErrorCode::NoFile);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0], "test.rib:6: ReadArchive: cannot find archive \"missing.rib\" (search path \"/nonexistent:" +
                            dir("libB") + ":" + dir("libA") + "\")");
}

TEST_F(ArchiveFiles, TheIncludingDirectoryComesBeforeTheSearchPath) {
  write("elsewhere/x.rib", "Sphere 1 -1 1 360\n");
  write("scene/lib/x.rib", "Cone 1 1 360\n");
  StateRun run;
  run.read("Option \"searchpath\" \"string archive\" [\"" + dir("scene/lib") + "\"]\nWorldBegin\nReadArchive \"x.rib\"\nWorldEnd\n",
           dir("elsewhere/main.rib"));
  ASSERT_EQ(run.frame().primitives.size(), 1u);
  EXPECT_EQ(run.frame().primitives[0].request.id, rib::RequestId::Sphere);  // including directory first
}

TEST_F(ArchiveFiles, SelfIncludingFileIsStoppedAndDepthIsBounded) {
  std::string self = write("self.rib", "Sphere 1 -1 1 360\nReadArchive \"self.rib\"\n");
  write("chain1.rib", "Sphere 1 -1 1 360\nReadArchive \"chain2.rib\"\n");
  write("chain2.rib", "Sphere 1 -1 1 360\nReadArchive \"chain3.rib\"\n");
  write("chain3.rib", "Sphere 1 -1 1 360\n");
  StateRun run;
  run.read("WorldBegin\nReadArchive \"self.rib\"\nWorldEnd\n", dir("main.rib"));
  EXPECT_EQ(run.frame().primitives.size(), 1u);
  auto nesting = run.withCode(ErrorCode::Nesting);
  ASSERT_EQ(nesting.size(), 1u);
  EXPECT_EQ(nesting[0], self + ":2: ReadArchive: " + self + " reads itself (" + self + " -> " + self + "); not read again");

  GraphicsStateSettings shallow;
  shallow.limits.maxArchiveDepth = 2;
  StateRun limited(shallow);
  limited.read("WorldBegin\nReadArchive \"chain1.rib\"\nWorldEnd\n", dir("main.rib"));
  EXPECT_EQ(limited.frame().primitives.size(), 2u);
  auto limit = limited.withCode(ErrorCode::Limit);
  ASSERT_EQ(limit.size(), 1u);
  EXPECT_NE(limit[0].find("archives nested deeper than 2 levels"), std::string::npos);
}

TEST_F(ArchiveFiles, DelayedReadArchiveReadsInPlaceWithItsOwnAttributeScope) {
  write("proc.rib", "Color [0 1 0]\nTranslate 0 0 3\nAttributeBegin\nSphere 1 -1 1 360\n");
  StateRun run;
  run.read(R"(WorldBegin
Translate 1 0 0
Procedural "DelayedReadArchive" ["proc.rib"] [-1 1 -1 1 -1 1]
Disk 0 1 360
Procedural "DynamicLoad" ["thing.so" ""] [-1 1 -1 1 -1 1]
WorldEnd
)",
           dir("main.rib"));
  const auto& prims = run.frame().primitives;
  ASSERT_EQ(prims.size(), 2u);
  EXPECT_EQ(prims[0].attributes->color, (std::vector<float>{0, 1, 0}));
  Point3 sphere = prims[0].objectToWorld.first().transformPoint({0, 0, 0});
  EXPECT_NEAR(sphere.x, 1, 1e-9);
  EXPECT_NEAR(sphere.z, 3, 1e-9);
  EXPECT_EQ(prims[1].attributes->color, (std::vector<float>{1, 1, 1}));
  EXPECT_TRUE(prims[1].objectToWorld.first() == translateMatrix(1, 0, 0));
  EXPECT_EQ(run.withCode(ErrorCode::Nesting).size(), 1u);  // the AttributeBegin it left open
  auto unimplemented = run.withCode(ErrorCode::Unimplement);
  ASSERT_EQ(unimplemented.size(), 1u);
  EXPECT_NE(unimplemented[0].find("DynamicLoad procedurals"), std::string::npos);
}

TEST_F(ArchiveFiles, RunProgramIsRefusedUnlessEnabled) {
  std::string script = write("gen.sh",
                             "read detail args\n"
                             "echo \"Sphere $args -$args $args 360\"\n"
                             "echo \"Attribute \\\"user\\\" \\\"float detail\\\" [$detail]\"\n"
                             "echo \"Disk 0 1 360\"\n"
                             "printf '\\377'\n");
  std::string rib = "WorldBegin\nProcedural \"RunProgram\" [\"sh " + script + "\" \"2\"] [-1 1 -1 1 -1 1]\nWorldEnd\n";
  StateRun refused;
  refused.read(rib);
  EXPECT_TRUE(refused.frame().primitives.empty());
  auto incapable = refused.withCode(ErrorCode::Incapable);
  ASSERT_EQ(incapable.size(), 1u);
  EXPECT_EQ(incapable[0], "test.rib:2: Procedural: RunProgram \"sh " + script +
                              "\" refused: running programs named in a RIB is disabled "
                              "(GraphicsStateSettings::allowRunProgram)");

  GraphicsStateSettings allow;
  allow.allowRunProgram = true;
  StateRun ran(allow);
  ran.read("Format 100 100 1\nProjection \"perspective\" \"fov\" [90]\nTranslate 0 0 2\n" + rib);
  ASSERT_TRUE(ran.errors().empty()) << ran.errors().front();
  const auto& prims = ran.frame().primitives;
  ASSERT_EQ(prims.size(), 2u);
  EXPECT_FLOAT_EQ(prims[0].request.arg<rib::SphereArgs>().radius(), 2);
  // The bound, 1 to 3 units in front of a 90 degree camera, fills the 100x100 image at its
  // near face: the detail the program was told is the whole image's area.
  const rib::ParamList& user = prims[1].attributes->attributes.at("user");
  EXPECT_NEAR(user.at(0).floats()->at(0), 10000, 1);

  StateRun failing(allow);
  failing.read("WorldBegin\nProcedural \"RunProgram\" [\"/nonexistent/program\" \"\"] [-1 1 -1 1 -1 1]\nWorldEnd\n");
  EXPECT_EQ(failing.withCode(ErrorCode::System).size(), 1u);
}

}  // namespace
}  // namespace ribfarm::state
