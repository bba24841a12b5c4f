// Binary RIB as RISpec 3.2 appendix C encodes it, written byte by byte.
#include <gtest/gtest.h>

#include "renderer/rib/ArgumentViews.h"
#include "renderer/rib/RibWriter.h"
#include "tests/rib/RecordingHandler.h"

namespace ribfarm::rib {
namespace {

using testing::parse;

std::string bytes(std::initializer_list<int> b) {
  std::string s;
  for (int c : b) s += char(c);
  return s;
}

// 0246 code "name": define request; 0314 code: use it.
std::string defineRequest(int code, std::string_view name) {
  return bytes({0246, code, 0220 + int(name.size())}) + std::string(name);
}

TEST(Binary, NumbersStringsAndRequests) {
  std::string rib = defineRequest(1, "Sphere") + bytes({0314, 1}) +
                    bytes({0244, 0x3f, 0x80, 0, 0}) +                      // float32 1.0
                    bytes({0205, 0xff, 0x00}) +                            // fixed point: -256/256 = -1
                    bytes({0200, 1}) +                                     // int8 1
                    bytes({0245, 0x40, 0x76, 0x80, 0, 0, 0, 0, 0});        // float64 360
  rib += bytes({0315, 7, 0222}) + "Kd" + bytes({0317, 7}) + bytes({0244, 0x3f, 0, 0, 0});  // "Kd" 0.5 via defined string
  rib += defineRequest(2, "Format") + bytes({0314, 2, 0201, 0x02, 0x80, 0201, 0x01, 0xe0, 0244, 0x3f, 0x80, 0, 0});
  auto p = parse(rib);
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  ASSERT_EQ(p.requests.size(), 2u);
  const Request& s = p.requests[0];
  EXPECT_EQ(s.id, RequestId::Sphere);
  const auto sphere = s.arg<SphereArgs>();
  EXPECT_EQ(sphere.radius(), 1.f);
  EXPECT_EQ(sphere.zmin(), -1.f);
  EXPECT_EQ(sphere.zmax(), 1.f);
  EXPECT_EQ(sphere.thetamax(), 360.f);
  ASSERT_EQ(s.params.size(), 1u);
  EXPECT_EQ(s.params[0].token, "Kd");
  EXPECT_EQ(*s.params[0].floats(), FloatArray{0.5f});
  EXPECT_EQ(p.requests[1].arg<FormatArgs>().xresolution(), 640);
  EXPECT_EQ(p.requests[1].arg<FormatArgs>().yresolution(), 480);
}

TEST(Binary, FloatArraysAndLongStrings) {
  std::string name(300, 'x');
  std::string rib = defineRequest(3, "Polygon") + bytes({0314, 3, 0221}) + "P" +
                    bytes({0310, 3, 0, 0, 0, 0, 0x3f, 0x80, 0, 0, 0x40, 0, 0, 0}) +
                    defineRequest(4, "Attribute") + bytes({0314, 4, 0232}) + "identifier" + bytes({0224}) + "name" +
                    bytes({0241, 0x01, 0x2c}) + name;
  auto p = parse(rib, 3);
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  ASSERT_EQ(p.requests.size(), 2u);
  EXPECT_EQ(*p.requests[0].param("P")->floats(), (FloatArray{0, 1, 2}));
  EXPECT_EQ((*p.requests[1].param("name")->strings())[0], name);
}

// Writers differ: some write counts as unsigned bytes (200 as the single byte 0310), some
// signed (200 as two bytes). Counts and indices read right either way.
TEST(Binary, IntegerArraysAcceptSignedAndUnsignedWriters) {
  std::string rib = defineRequest(5, "GeneralPolygon") + bytes({0314, 5}) + "[" + bytes({0200, 200}) + "]" +
                    bytes({0221}) + "P" + bytes({0310, 0}) + defineRequest(6, "GeneralPolygon") + bytes({0314, 6}) +
                    "[" + bytes({0201, 0, 200}) + "]" + bytes({0221}) + "P" + bytes({0310, 0});
  auto p = parse(rib);
  ASSERT_EQ(p.requests.size(), 2u) << ::testing::PrintToString(p.messages());
  EXPECT_EQ(p.requests[0].arg<GeneralPolygonArgs>().nvertices(), IntArray{200});
  EXPECT_EQ(p.requests[1].arg<GeneralPolygonArgs>().nvertices(), IntArray{200});
}

// A negative index is invalid, but it must survive a binary round trip so tools can report it:
// RibWriter writes it in 4 bytes, which readers take as signed.
TEST(Binary, NegativeIndicesRoundTrip) {
  auto p = parse("GeneralPolygon [-1 3 200 -70000] \"P\" []\n");
  ASSERT_EQ(p.requests.size(), 1u);
  std::string out;
  {
    RibWriter w([&](const char* d, size_t n) { out.append(d, n); return true; }, {RibEncoding::Binary, false, false});
    w.request(p.requests[0]);
  }
  auto back = parse(out);
  ASSERT_EQ(back.requests.size(), 1u);
  EXPECT_EQ(back.requests[0].arg<GeneralPolygonArgs>().nvertices(), (IntArray{-1, 3, 200, -70000}));
}

TEST(Binary, MixesWithAscii) {
  std::string rib = "WorldBegin\n" + defineRequest(9, "Translate") + bytes({0314, 9, 0200, 1}) + " 2 " +
                    bytes({0244, 0x40, 0x40, 0, 0}) + "\nWorldEnd\n";
  auto p = parse(rib, 1);
  ASSERT_TRUE(p.ok) << ::testing::PrintToString(p.messages());
  ASSERT_EQ(p.requests.size(), 3u);
  const auto translate = p.requests[1].arg<TranslateArgs>();
  EXPECT_EQ(translate.dx(), 1.f);
  EXPECT_EQ(translate.dy(), 2.f);
  EXPECT_EQ(translate.dz(), 3.f);
}

TEST(Binary, UndefinedCodesAreErrorsNotCrashes) {
  auto p = parse(bytes({0314, 42}) + "WorldBegin\n" + bytes({0317, 3}) + bytes({0377}) + "WorldEnd\n");
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.requests.size(), 2u);
  auto m = p.messages();
  ASSERT_GE(m.size(), 3u);
  EXPECT_EQ(m[0], "test.rib:byte 0: binary request code 42 used before it was defined");
  EXPECT_NE(m[1].find("binary string id 3 used before it was defined"), std::string::npos);
  EXPECT_NE(m[2].find("reserved binary code 0377"), std::string::npos);
}

TEST(Binary, AbsurdLengthsAreRefusedWithoutAllocating) {
  // A float array claiming 2^31 elements, and a string claiming 4 GB.
  auto a = parse("Polygon \"P\" " + bytes({0313, 0x80, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_FALSE(a.ok);
  ASSERT_FALSE(a.diagnostics.empty());
  EXPECT_EQ(a.diagnostics[0].code, ErrorCode::Limit);
  EXPECT_NE(a.messages()[0].find("binary float array of 2147483648 elements exceeds the limit"), std::string::npos);
  auto s = parse("Surface " + bytes({0243, 0xff, 0xff, 0xff, 0xff}) + "abc");
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.diagnostics[0].code, ErrorCode::Limit);
}

TEST(Binary, TruncatedDataIsReported) {
  auto p = parse("WorldBegin\nPolygon \"P\" " + bytes({0310, 9, 0, 0}));
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.requests.size(), 1u);
  EXPECT_NE(::testing::PrintToString(p.messages()).find("binary data cut off at end of stream"), std::string::npos);
}

}  // namespace
}  // namespace ribfarm::rib
