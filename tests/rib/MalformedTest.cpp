// Bad input: every problem is reported with file, line and request, and reading goes on.
#include <gtest/gtest.h>
#include <zlib.h>

#include "renderer/rib/ArgumentViews.h"
#include "tests/rib/RecordingHandler.h"

namespace ribfarm::rib {
namespace {

using testing::parse;

// The request ids delivered, as names, so tests can show what survived an error.
std::vector<std::string> names(const testing::Parsed& p) {
  std::vector<std::string> n;
  for (const auto& r : p.requests) n.emplace_back(r.name());
  return n;
}

TEST(Malformed, UnknownRequestIsSkippedUpToTheNextRequest) {
  auto p = parse("WorldBegin\nFrobnicate 1 2 \"x\" [3]\nSphere 1 -1 1 360\nWorldEnd\n", 0, "scene.rib");
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.messages(), std::vector<std::string>{"scene.rib:2: unknown request 'Frobnicate'"});
  EXPECT_EQ(names(p), (std::vector<std::string>{"WorldBegin", "Sphere", "WorldEnd"}));
}

TEST(Malformed, JunkLineGivesOneError) {
  auto p = parse("set -x\nWorldBegin\n");
  EXPECT_EQ(p.messages(), std::vector<std::string>{"test.rib:1: unknown request 'set'"});
  EXPECT_EQ(names(p), std::vector<std::string>{"WorldBegin"});
}

TEST(Malformed, WrongArgumentCounts) {
  auto p = parse("Sphere 1 -1\nTranslate 1 2 3 4\nRotate 90 0 1 0\n", 0, "s.rib");
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.messages(), (std::vector<std::string>{"s.rib:1: Sphere: expected 4 arguments, got 2",
                                                    "s.rib:2: number outside a request"}));
  EXPECT_EQ(names(p), (std::vector<std::string>{"Translate", "Rotate"}));
}

TEST(Malformed, WrongArgumentTypes) {
  auto p = parse("Format \"640\" 480 1\nFrameBegin 1.5\nBound [0 1 0 1]\nWorldBegin\n");
  auto m = p.messages();
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0], "test.rib:1: Format: expected an integer, got string \"640\"");
  EXPECT_EQ(m[1], "test.rib:2: FrameBegin: expected an integer, got 1.5");
  EXPECT_EQ(m[2], "test.rib:3: Bound: argument 1 needs 6 numbers, got 4");
  EXPECT_EQ(names(p), std::vector<std::string>{"WorldBegin"});
}

TEST(Malformed, UnterminatedStringAtEndOfStream) {
  auto p = parse("WorldBegin\nSurface \"plastic\n");
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.messages(), std::vector<std::string>{"test.rib:2: Surface: unterminated string at end of stream"});
  EXPECT_EQ(names(p), std::vector<std::string>{"WorldBegin"});
}

TEST(Malformed, UnterminatedArrayEndsAtTheNextRequest) {
  auto p = parse("Polygon \"P\" [0 0 0 1 0 0 1 1 0\nSphere 1 -1 1 360\n");
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.messages(), std::vector<std::string>{"test.rib:1: Polygon: unterminated array (missing ']' before Sphere)"});
  EXPECT_EQ(names(p), std::vector<std::string>{"Sphere"});
}

TEST(Malformed, StrayBrackets) {
  auto p = parse("]\nWorldBegin ]\nColor [1 [0] 0]\n");
  auto m = p.messages();
  ASSERT_GE(m.size(), 3u);
  EXPECT_EQ(m[0], "test.rib:1: ']' without '['");
  EXPECT_EQ(m[1], "test.rib:2: ']' without '['");
  EXPECT_EQ(m[2], "test.rib:3: Color: nested '[' inside an array");
}

TEST(Malformed, ParameterProblems) {
  auto p = parse(
      "Surface \"plastic\" \"Kd\"\n"
      "Surface \"plastic\" \"Kd\" \"high\"\n"
      "Surface \"plastic\" 0.5\n"
      "Surface \"plastic\" \"nosuch\" 1\n"
      "Surface \"plastic\" \"uniform flot x\" 1\n"
      "PointsPolygons [3] [0 1 2.5] \"P\" [0 0 0 1 0 0 0 1 0]\n");
  auto m = p.messages();
  ASSERT_EQ(m.size(), 6u) << ::testing::PrintToString(m);
  EXPECT_EQ(m[0], "test.rib:1: Surface: parameter \"Kd\" has no value");
  EXPECT_EQ(m[1], "test.rib:2: Surface: parameter \"Kd\" takes float values, not a string");
  EXPECT_EQ(m[2], "test.rib:3: Surface: expected a parameter name, got a number");
  EXPECT_EQ(m[3], "test.rib:4: Surface: warning: undeclared parameter \"nosuch\"");
  EXPECT_EQ(m[4], "test.rib:5: Surface: warning: malformed inline declaration \"uniform flot x\"");
  EXPECT_EQ(m[5], "test.rib:6: PointsPolygons: expected an integer, got 2.5");
  // Undeclared parameters are kept (untyped) so the request is not lost; errors drop it.
  EXPECT_EQ(names(p), (std::vector<std::string>{"Surface", "Surface"}));
}

TEST(Malformed, MalformedDeclare) {
  auto p = parse("Declare \"k\" \"uniform banana\"\nSurface \"s\" \"k\" 1\n");
  auto m = p.messages();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "test.rib:1: Declare: malformed declaration \"uniform banana\" for \"k\"");
  EXPECT_EQ(m[1], "test.rib:2: Surface: warning: undeclared parameter \"k\"");
}

TEST(Malformed, IntegerOutOfRange) {
  auto p = parse("FrameBegin 99999999999\nPointsPolygons [3] [0 1 4294967296] \"P\" []\n");
  auto m = p.messages();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "test.rib:1: FrameBegin: integer 99999999999 out of range");
  EXPECT_EQ(m[1], "test.rib:2: PointsPolygons: integer 4294967296 out of range");
}

TEST(Malformed, ArrayLimitIsEnforcedWhileReading) {
  ReaderLimits limits;
  limits.maxArrayElements = 8;
  auto p = parse("Polygon \"P\" [0 0 0 1 0 0 1 1 0]\nWorldBegin\n", 0, "test.rib", limits);
  EXPECT_EQ(p.messages(), std::vector<std::string>{"test.rib:1: Polygon: array longer than the limit of 8 elements"});
  EXPECT_EQ(names(p), std::vector<std::string>{"WorldBegin"});
}

TEST(Malformed, StringLimitIsEnforced) {
  ReaderLimits limits;
  limits.maxStringBytes = 4;
  auto p = parse("Surface \"plastic\"\nWorldBegin\n", 0, "test.rib", limits);
  EXPECT_EQ(p.messages(), std::vector<std::string>{"test.rib:1: Surface: string longer than the limit of 4 bytes"});
}

TEST(Malformed, BlocksPastTheDepthLimitAreLeftOutWholeWithOneError) {
  ReaderLimits limits;
  limits.maxBlockDepth = 3;
  auto p = parse("WorldBegin\nAttributeBegin\nTransformBegin\nAttributeBegin\nAttributeBegin\nSphere 1 -1 1 360\n"
                 "AttributeEnd\nAttributeEnd\nTransformEnd\nAttributeEnd\nWorldEnd\n",
                 0, "deep.rib", limits);
  EXPECT_EQ(p.messages(), std::vector<std::string>{"deep.rib:4: AttributeBegin: blocks nested deeper than the limit of "
                                                   "3; this one and what it holds are ignored"});
  EXPECT_EQ(names(p), (std::vector<std::string>{"WorldBegin", "AttributeBegin", "TransformBegin", "TransformEnd",
                                                "AttributeEnd", "WorldEnd"}));
}

TEST(Malformed, TruncatedGzipIsReported) {
  std::string text;
  for (int k = 0; k < 2000; ++k) text += "Sphere 1 -1 1 " + std::to_string(k) + "\n";
  std::string gz = testing::gzipBytes(text);
  auto p = parse(gz.substr(0, gz.size() / 2), 100, "cut.rib.gz");
  EXPECT_FALSE(p.ok);
  ASSERT_FALSE(p.diagnostics.empty());
  EXPECT_EQ(p.diagnostics.back().code, ErrorCode::BadFile);
  EXPECT_NE(p.messages().back().find("truncated gzip data"), std::string::npos);
  EXPECT_GT(p.requests.size(), 100u);  // everything before the cut was delivered
}

TEST(Malformed, CorruptGzipIsReported) {
  std::string gz("\x1f\x8b\x09\x00garbage-garbage-garbage", 27);  // compression method 9 does not exist
  auto p = parse(gz);
  EXPECT_FALSE(p.ok);
  ASSERT_FALSE(p.diagnostics.empty());
  EXPECT_NE(p.messages()[0].find("corrupt gzip data"), std::string::npos);
}

// A handle given as a binary float array must be one whole number, as an ASCII one must (such
// an array once passed as a handle and was written back as a float array, which reads back
// as an error: writing was no fixed point).
TEST(Malformed, AHandleGivenAsABinaryFloatArrayMustBeOneWholeNumber) {
  auto floats = [](const std::string& bits) { return std::string("\xc8\x01", 2) + bits; };  // a 1-float array
  auto p = parse("LightSource \"distantlight\" " + floats(std::string("\x3f\xc0\x00\x00", 4)) +  // 1.5
                 "\nLightSource \"distantlight\" " + floats(std::string("\x40\x00\x00\x00", 4)) + "\n");  // 2
  auto m = p.messages();
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m[0].find("LightSource: expected an integer, got 1.5"), std::string::npos) << m[0];
  ASSERT_EQ(names(p), std::vector<std::string>{"LightSource"});
  EXPECT_EQ(p.requests[0].arg<LightSourceArgs>().light(), Arg(2));
}

TEST(Malformed, UnexpectedCharacters) {
  auto p = parse("WorldBegin\n{ }\nWorldEnd\n");
  auto m = p.messages();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "test.rib:2: unexpected character '{'");
  EXPECT_EQ(names(p), (std::vector<std::string>{"WorldBegin", "WorldEnd"}));
}

TEST(Malformed, UnprintableCharactersAreShownAsTwoHexDigits) {
  auto p = parse("WorldBegin\n\x7f\x01\nWorldEnd\n");
  auto m = p.messages();
  ASSERT_GE(m.size(), 2u);
  EXPECT_EQ(m[0], "test.rib:2: unexpected character '\\x7F'");
  EXPECT_EQ(m[1], "test.rib:2: unexpected character '\\x01'");
}

// A diagnostic quoting the input shows its control characters and bytes past ASCII as
// "\xNN", so a RIB cannot write terminal escapes or invalid UTF-8 into a log or a terminal.
TEST(Malformed, QuotedInputIsEscapedInDiagnostics) {
  auto p = parse("Format \"6\x1b[2J\x80\xff\" 480 1\nTranslate 1 2 \"a\x07\xc3\xa9\"\n");
  EXPECT_EQ(p.messages(), (std::vector<std::string>{
                              "test.rib:1: Format: expected an integer, got string \"6\\x1B[2J\\x80\\xFF\"",
                              "test.rib:2: Translate: expected a float, got string \"a\\x07\\xC3\\xA9\"",
                          }));
}

}  // namespace
}  // namespace ribfarm::rib
