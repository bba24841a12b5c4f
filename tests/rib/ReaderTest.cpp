#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>

#include "renderer/rib/ArgumentViews.h"
#include "tests/rib/RecordingHandler.h"

namespace ribfarm::rib {
namespace {

using testing::parse;

TEST(Reader, PositionalArgumentsFollowTheSignature) {
  auto p = parse("Sphere 1 -1 1 360\nFormat 640 480 1\nColor 1 0.5 0\nColor [0.25 0.5 1]\nBound [0 1 0 1 0 1]\n");
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  ASSERT_EQ(p.requests.size(), 5u);
  EXPECT_EQ(p.requests[0].id, RequestId::Sphere);
  const auto sphere = p.requests[0].arg<SphereArgs>();
  EXPECT_EQ(sphere.radius(), 1.f);
  EXPECT_EQ(sphere.zmin(), -1.f);
  EXPECT_EQ(sphere.thetamax(), 360.f);
  EXPECT_EQ(p.requests[1].arg<FormatArgs>().xresolution(), 640);
  EXPECT_EQ(p.requests[1].arg<FormatArgs>().yresolution(), 480);
  EXPECT_EQ(p.requests[2].arg<ColorArgs>().color(), (FloatArray{1, 0.5f, 0}));
  EXPECT_EQ(p.requests[3].arg<ColorArgs>().color(), (FloatArray{0.25f, 0.5f, 1}));
  EXPECT_EQ(p.requests[4].arg<BoundArgs>().bound().size(), 6u);
}

TEST(Reader, ParametersAreTypedByDeclarations) {
  auto p = parse(
      "Declare \"Kfb\" \"uniform float[2]\"\n"
      "Surface \"plastic\" \"Ka\" 0 \"Kfb\" [1 2] \"uniform color base\" [1 0 0] \"string map\" \"a.tex\"\n"
      "PointsPolygons [3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0] \"facevarying float[2] uv\" [0 0 1 0 0 1]\n");
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  ASSERT_EQ(p.requests.size(), 3u);
  const Request& s = p.requests[1];
  ASSERT_EQ(s.params.size(), 4u);
  EXPECT_EQ(*s.param("Ka")->floats(), FloatArray{0});
  EXPECT_EQ(s.param("Kfb")->decl.arraySize, 2);
  EXPECT_EQ(s.param("base")->decl.type, ValueType::Color);
  EXPECT_EQ(s.param("base")->token, "uniform color base");
  EXPECT_EQ((*s.param("map")->strings())[0], "a.tex");
  const Request& pp = p.requests[2];
  EXPECT_EQ(pp.arg<PointsPolygonsArgs>().nvertices(), IntArray{3});
  EXPECT_EQ(pp.arg<PointsPolygonsArgs>().vertices(), (IntArray{0, 1, 2}));
  EXPECT_EQ(pp.param("P")->decl.storageClass, StorageClass::Vertex);
  EXPECT_EQ(pp.param("uv")->decl.storageClass, StorageClass::FaceVarying);
  EXPECT_EQ(pp.param("uv")->floats()->size(), 6u);
}

TEST(Reader, IntegerParametersStayIntegers) {
  auto p = parse("Option \"limits\" \"bucketsize\" [32 16] \"integer gridsize\" 256\n");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(*p.requests[0].param("bucketsize")->ints(), (IntArray{32, 16}));
  EXPECT_EQ(*p.requests[0].param("gridsize")->ints(), IntArray{256});
}

TEST(Reader, ParameterListsContinueOverLines) {
  auto p = parse("Polygon\n  \"P\" [0 0 0\n 1 0 0\n 1 1 0]\n  # a comment inside\n  \"Cs\" [1 0 0 0 1 0 0 0 1]\nWorldEnd\n");
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  ASSERT_EQ(p.requests.size(), 2u);
  EXPECT_EQ(p.requests[0].params.size(), 2u);
  EXPECT_EQ(p.requests[0].param("Cs")->floats()->size(), 9u);
  ASSERT_EQ(p.comments.size(), 1u);
  EXPECT_EQ(p.comments[0].first, " a comment inside");
}

TEST(Reader, StructureCommentsAreKept) {
  auto p = parse("##RenderMan RIB-Structure 1.1\n##Frames 10\n# plain\nWorldBegin\n");
  ASSERT_EQ(p.comments.size(), 3u);
  EXPECT_EQ(p.comments[0], (std::pair<std::string, bool>{"RenderMan RIB-Structure 1.1", true}));
  EXPECT_EQ(p.comments[1], (std::pair<std::string, bool>{"Frames 10", true}));
  EXPECT_EQ(p.comments[2], (std::pair<std::string, bool>{" plain", false}));
}

TEST(Reader, StringEscapes) {
  auto p = parse("Attribute \"identifier\" \"name\" \"a\\\"b\\\\c\\n\\101\"\n");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ((*p.requests[0].param("name")->strings())[0], "a\"b\\c\nA");
}

TEST(Reader, NumberForms) {
  auto p = parse("Translate .5 -2.5e1 +3\nRotate 1e-3 0 0 1\n");
  ASSERT_TRUE(p.ok);
  const auto translate = p.requests[0].arg<TranslateArgs>();
  EXPECT_FLOAT_EQ(translate.dx(), 0.5f);
  EXPECT_FLOAT_EQ(translate.dy(), -25.f);
  EXPECT_FLOAT_EQ(translate.dz(), 3.f);
  EXPECT_FLOAT_EQ(p.requests[1].arg<RotateArgs>().angle(), 0.001f);
}

TEST(Reader, AlternativeFormsOfARequest) {
  auto p = parse(
      "DepthOfField\nDepthOfField 22 0.05 5\n"
      "SubdivisionMesh \"catmull-clark\" [3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0]\n"
      "SubdivisionMesh \"catmull-clark\" [3] [0 1 2] [\"crease\"] [2 1] [0 1] [2] \"P\" [0 0 0 1 0 0 0 1 0]\n"
      "LightSource \"spotlight\" \"key\"\nLightSource \"spotlight\" 2 \"intensity\" 3\n"
      "Basis \"bezier\" 3 [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] 1\n");
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  ASSERT_EQ(p.requests.size(), 7u);
  EXPECT_TRUE(p.requests[0].args.empty());
  EXPECT_EQ(p.requests[1].args.size(), 3u);
  EXPECT_EQ(p.requests[2].args.size(), 3u);
  EXPECT_EQ(p.requests[2].params.size(), 1u);
  EXPECT_EQ(p.requests[3].args.size(), 7u);
  EXPECT_EQ(p.requests[3].arg<SubdivisionMeshArgs>().tags(), StringArray{"crease"});
  EXPECT_EQ(p.requests[4].arg<LightSourceArgs>().light(), Arg("key"));
  EXPECT_EQ(p.requests[5].arg<LightSourceArgs>().light(), Arg(2));
  EXPECT_EQ(p.requests[6].arg<BasisArgs>().ubasis(), Arg("bezier"));
  EXPECT_EQ(std::get<FloatArray>(p.requests[6].arg<BasisArgs>().vbasis()).size(), 16u);
}

TEST(Reader, OneElementArraysFillScalarSlots) {
  auto p = parse("Sphere [1] [-1] [1] [360]\nFrameBegin [7]\n");
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  EXPECT_EQ(p.requests[0].arg<SphereArgs>().radius(), 1.f);
  EXPECT_EQ(p.requests[1].arg<FrameBeginArgs>().frame(), 7);
}

TEST(Reader, OutOfRangeNumbersKeepTheirSign) {
  auto p = parse("Polygon \"P\" [-1e999 1e999 1e-999 -1e-999 3.4e39 1e-50]\nTranslate -1e999 0 0\n");
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  const FloatArray& v = *p.requests[0].param("P")->floats();
  EXPECT_TRUE(std::isinf(v[0]) && v[0] < 0);
  EXPECT_TRUE(std::isinf(v[1]) && v[1] > 0);
  EXPECT_EQ(v[2], 0.f);
  EXPECT_TRUE(v[3] == 0.f && std::signbit(v[3]));
  EXPECT_TRUE(std::isinf(v[4]));
  EXPECT_EQ(v[5], 0.f);
  const float dx = p.requests[1].arg<TranslateArgs>().dx();
  EXPECT_TRUE(std::isinf(dx) && dx < 0);
}

// Any chunking of the stream gives the same requests and the same diagnostics.
TEST(Reader, ChunkSizeDoesNotMatter) {
  std::string text = testing::readFileBytes(RIBFARM_SOURCE_DIR "/scenes/corpus/every_request.rib");
  ASSERT_FALSE(text.empty());
  auto whole = parse(text);
  ASSERT_TRUE(whole.ok) << ::testing::PrintToString(whole.messages());
  for (size_t chunk : {1, 2, 3, 7, 64, 4093}) {
    auto part = parse(text, chunk);
    ASSERT_EQ(part.requests.size(), whole.requests.size()) << "chunk " << chunk;
    for (size_t k = 0; k < whole.requests.size(); ++k) {
      EXPECT_TRUE(part.requests[k].sameAs(whole.requests[k])) << "chunk " << chunk << " request " << k;
      EXPECT_EQ(part.requests[k].where.line, whole.requests[k].where.line);
    }
    EXPECT_EQ(part.comments, whole.comments);
  }
}

// Requests are delivered as soon as they are known to be complete, not at end of stream.
TEST(Reader, EmitsRequestsIncrementally) {
  testing::RecordingHandler h;
  RibReader reader(h, nullptr);
  auto feed = [&](std::string_view s) { reader.feed(s.data(), s.size()); };
  feed("WorldBegin\n");
  EXPECT_EQ(h.requests.size(), 1u);  // no arguments: complete at once
  feed("Translate 1 2 3");
  EXPECT_EQ(h.requests.size(), 1u);  // "3" may continue
  feed(" ");
  EXPECT_EQ(h.requests.size(), 2u);  // fixed arity reached
  feed("Sphere 1 -1 1 360 \"uniform float k\" 1 ");
  EXPECT_EQ(h.requests.size(), 2u);  // a parameter list may go on
  feed("AttributeEnd\n");
  EXPECT_EQ(h.requests.size(), 4u);
  EXPECT_EQ(h.requests[2].id, RequestId::Sphere);
  EXPECT_TRUE(reader.finish());
}

std::string gzipped(const std::string& plain) { return testing::gzipBytes(plain); }

TEST(Reader, GzipIsDetectedFromTheBytes) {
  std::string gz = gzipped("WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n");
  ASSERT_EQ(uint8_t(gz[0]), 0x1f);
  for (size_t chunk : {1, 5, 0}) {
    auto p = parse(gz, chunk);
    ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
    ASSERT_EQ(p.requests.size(), 3u);
    EXPECT_EQ(p.requests[1].id, RequestId::Sphere);
  }
}

TEST(Reader, ConcatenatedGzipMembersAreOneStream) {
  auto p = parse(gzipped("WorldBegin\nSphere 1 -1 ") + gzipped("1 360\nWorldEnd\n"), 3);
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  ASSERT_EQ(p.requests.size(), 3u);
  EXPECT_EQ(p.requests[1].arg<SphereArgs>().thetamax(), 360.f);
}

}  // namespace
}  // namespace ribfarm::rib
