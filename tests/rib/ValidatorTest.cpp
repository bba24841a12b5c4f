#include <gtest/gtest.h>

#include "renderer/rib/Validator.h"
#include "tests/rib/RecordingHandler.h"

namespace ribfarm::rib {
namespace {

std::vector<std::string> check(std::string_view text) {
  std::vector<std::string> out;
  auto sink = [&](const Diagnostic& d) { out.push_back(d.format()); };
  Validator v(sink);
  RibReader reader(v, sink, {{}, "v.rib"});
  reader.feed(text.data(), text.size());
  reader.finish();
  return out;
}

TEST(Validator, AcceptsTheCorpus) {
  for (const char* f : {"every_request.rib", "exporter_style.rib", "multi_frame.rib"}) {
    std::string text = testing::readFileBytes(std::string(RIBFARM_SOURCE_DIR "/scenes/corpus/") + f);
    EXPECT_EQ(check(text), std::vector<std::string>{}) << f;
  }
}

TEST(Validator, VariableCountsFollowTheirClass) {
  auto m = check(
      "Polygon \"P\" [0 0 0 1 0 0 1 1 0] \"N\" [0 0 1 0 0 1]\n"
      "PointsPolygons [3 3] [0 1 2 2 1 3] \"P\" [0 0 0 1 0 0 0 1 0 1 1 0] \"uniform float k\" [1]\n"
      "PointsPolygons [3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0] \"facevarying float[2] st\" [0 0 1 0]\n"
      "Sphere 1 -1 1 360 \"varying color Cs\" [1 0 0]\n"
      "Sphere 1 -1 1 360 \"constant float k\" [1 2]\n");
  ASSERT_EQ(m.size(), 5u);
  EXPECT_EQ(m[0], "v.rib:1: Polygon: parameter \"N\" (varying normal) needs 9 values, got 6");
  EXPECT_EQ(m[1], "v.rib:2: PointsPolygons: parameter \"uniform float k\" (uniform float) needs 2 values, got 1");
  EXPECT_EQ(m[2], "v.rib:3: PointsPolygons: parameter \"facevarying float[2] st\" (facevarying float[2]) needs 6 values, got 4");
  EXPECT_EQ(m[3], "v.rib:4: Sphere: parameter \"varying color Cs\" (varying color) needs 12 values, got 3");
  EXPECT_EQ(m[4], "v.rib:5: Sphere: parameter \"constant float k\" (constant float) needs 1 values, got 2");
}

TEST(Validator, PatchMeshCountsDependOnBasisSteps) {
  // 7 x 4 control points: bezier (step 3) gives 2 x 1 patches and 3 x 2 varying values;
  // b-spline (step 1) gives 4 x 1 patches and 5 x 2 varying values.
  std::string pts = "\"P\" [";
  for (int k = 0; k < 7 * 4; ++k) pts += "0 0 0 ";
  pts += "]";
  std::string bezierK = "\"varying float k\" [1 1 1 1 1 1]";          // 3 x 2
  std::string bsplineK = "\"varying float k\" [1 1 1 1 1 1 1 1 1 1]";  // 5 x 2
  EXPECT_EQ(check("PatchMesh \"bicubic\" 7 \"nonperiodic\" 4 \"nonperiodic\" " + pts + " " + bezierK + "\n"), std::vector<std::string>{});
  EXPECT_EQ(check("Basis \"b-spline\" 1 \"b-spline\" 1\nPatchMesh \"bicubic\" 7 \"nonperiodic\" 4 \"nonperiodic\" " + pts + " " + bsplineK + "\n"),
            std::vector<std::string>{});
  // The basis is an attribute: AttributeEnd restores bezier.
  auto m = check("AttributeBegin\nBasis \"b-spline\" 1 \"b-spline\" 1\nAttributeEnd\nPatchMesh \"bicubic\" 7 \"nonperiodic\" 4 \"nonperiodic\" " + pts + " " + bsplineK + "\n");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "v.rib:4: PatchMesh: parameter \"varying float k\" (varying float) needs 6 values, got 10");
}

TEST(Validator, ColorSamplesChangeColorSizes) {
  auto m = check("ColorSamples [1 1 1] [0.3 0.3 0.3]\nColor [0.5]\nSurface \"s\" \"color c\" [1]\nSurface \"s\" \"color c\" [1 0 0]\n");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "v.rib:4: Surface: parameter \"color c\" (color) needs 1 values, got 3");
}

TEST(Validator, NamesAndPrimitiveShapes) {
  auto m = check(
      "PixelFilter \"blurry\" 2 2\nProjection \"fisheye\"\nPatch \"trilinear\" \"P\" [0 0 0]\n"
      "Polygon \"Cs\" [1 0 0]\nPointsPolygons [3] [0 1 2 3] \"P\" [0 0 0]\n"
      "PointsGeneralPolygons [2] [3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0]\n"
      "Curves \"cubic\" [5] \"nonperiodic\" \"P\" [0 0 0 1 0 0 2 0 0 3 0 0 4 0 0]\n"
      "NuPatch 2 2 [0 0 1] 0 1 2 2 [0 0 1 1] 0 1 \"P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n"
      "TrimCurve [2] [2] [0 0 1 1] [0] [1] [2] [0 1] [0 1] [1 1]\n");
  ASSERT_EQ(m.size(), 9u) << ::testing::PrintToString(m);
  EXPECT_EQ(m[0].substr(0, 42), "v.rib:1: PixelFilter: filter \"blurry\" is n");
  EXPECT_EQ(m[1], "v.rib:2: Projection: projection \"fisheye\" is not one of \"perspective\", \"orthographic\", \"null\"");
  EXPECT_EQ(m[2], "v.rib:3: Patch: patch type must be \"bilinear\" or \"bicubic\", not \"trilinear\"");
  EXPECT_EQ(m[3], "v.rib:4: Polygon: no \"P\", \"Pw\" or \"Pz\" to give the vertices");
  EXPECT_EQ(m[4], "v.rib:5: PointsPolygons: nverts adds up to 3 vertices but the index array has 4");
  EXPECT_EQ(m[5], "v.rib:6: PointsGeneralPolygons: nloops adds up to 2 loops but nverts has 1");
  EXPECT_EQ(m[6], "v.rib:7: Curves: a cubic curve of 5 vertices does not fit the basis step 3");
  EXPECT_EQ(m[7], "v.rib:8: NuPatch: uknot needs nu+uorder = 4 values, got 3");
  EXPECT_EQ(m[8], "v.rib:9: TrimCurve: order, min, max and n need one value per curve (2)");
}

TEST(Validator, SubdivisionTags) {
  auto m = check(
      "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2 1] [0 1] [] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n"
      "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"wrinkle\"] [0 0] [] [] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "v.rib:1: SubdivisionMesh: tags need 2 integer and 1 float arguments, got 2 and 0");
  EXPECT_EQ(m[1], "v.rib:2: SubdivisionMesh: unknown subdivision tag \"wrinkle\"");
}

}  // namespace
}  // namespace ribfarm::rib
