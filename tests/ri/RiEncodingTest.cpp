// ASCII, binary and gzip output of the same calls read back as the same requests, with
// floats exactly as given.
#include <cmath>
#include <fstream>
#include <limits>

#include "renderer/rib/ArgumentViews.h"
#include "tests/ri/RiTestSupport.h"

namespace ribfarm::ri::test {
namespace {

class RiEncodingTest : public RiTest {
 protected:
  // A scene touching every kind of value: strings, ints, float and string arrays, parameters
  // of each storage type, comments and verbatim text.
  static void writeScene(const std::string& path) {
    RiBegin(path.c_str());
    RiArchiveRecord(RI_STRUCTURE, "Scene %s", "encoding");
    RiFormat(320, 240, 1);
    RiWorldBegin();
    RtFloat intensity = 0.5f;
    RiLightSource(RI_POINTLIGHT, RI_INTENSITY, &intensity, RI_NULL);
    RtString texture = "grid.tx";
    RiSurface(RI_PAINTEDPLASTIC, RI_TEXTURENAME, &texture, RI_NULL);
    RtInt count[2] = {7, -3};
    RiAttribute("user", "integer[2] counts", count, RI_NULL);
    RtFloat P[12] = {0.1f, 0.2f, 0.3f, 1.f / 3, 2.f / 3, 1, -1e-30f, 1e30f, 0, 7, 8, 9};
    RiPolygon(4, RI_P, P, RI_NULL);
    RtInt nverts[1] = {3}, verts[3] = {0, 1, 2};
    RiPointsPolygons(1, nverts, verts, RI_P, P, RI_NULL);
    RiArchiveRecord(RI_VERBATIM, "Disk 0 1 360\n");
    RiArchiveRecord(RI_COMMENT, "after the verbatim text");
    RiWorldEnd();
    RiEnd();
  }

  static void expectSame(const ReadBack& a, const ReadBack& b) {
    EXPECT_TRUE(b.diagnostics.empty());
    ASSERT_EQ(a.requests.size(), b.requests.size());
    for (size_t k = 0; k < a.requests.size(); ++k)
      EXPECT_TRUE(a.requests[k].sameAs(b.requests[k])) << "request " << k << " " << a.requests[k].name();
    EXPECT_EQ(a.comments, b.comments);
  }

  static std::string firstBytes(const std::string& path, size_t n) {
    std::ifstream in(path, std::ios::binary);
    std::string s(n, '\0');
    in.read(s.data(), std::streamsize(n));
    s.resize(size_t(in.gcount()));
    return s;
  }
};

TEST_F(RiEncodingTest, BinaryAndGzipReadBackIdenticalToAscii) {
  std::string ascii = outputPath(".rib"), binary = outputPath("-bin.rib"), gz = outputPath("-gz.rib"),
              binaryGz = outputPath("-bingz.rib"), suffix = outputPath(".rib.gz");
  writeScene(ascii);
  selectOutput("binary", "none");
  writeScene(binary);
  selectOutput("ascii", "gzip");
  writeScene(gz);
  selectOutput("binary", "gzip");
  writeScene(binaryGz);
  selectOutput("ascii", "none");
  writeScene(suffix);  // ".gz" alone turns on gzip
  EXPECT_TRUE(reportedErrors().empty());

  ReadBack reference = readBack(ascii);
  EXPECT_TRUE(reference.diagnostics.empty());
  ASSERT_EQ(reference.requests.size(), 10u);
  EXPECT_EQ(reference.requests[8].id, rib::RequestId::Disk);  // the verbatim text
  for (const auto& path : {binary, gz, binaryGz, suffix}) {
    SCOPED_TRACE(path);
    expectSame(reference, readBack(path));
  }
  EXPECT_EQ(firstBytes(ascii, 2), "##");
  EXPECT_EQ(firstBytes(gz, 2), "\x1f\x8b");
  EXPECT_EQ(firstBytes(suffix, 2), "\x1f\x8b");
  EXPECT_EQ(firstBytes(binaryGz, 2), "\x1f\x8b");
  // Binary: the header comment, then request definitions (0246).
  std::string head = firstBytes(binary, 32);
  EXPECT_NE(head.find('\246'), std::string::npos);
}

TEST_F(RiEncodingTest, StringFormTokensSelectTheEncodingToo) {
  RtString format = "binary";
  RiOption("rib", "string format", &format, RI_NULL);
  std::string path = outputPath(".rib");
  writeScene(path);
  EXPECT_NE(firstBytes(path, 32).find('\246'), std::string::npos);
  EXPECT_TRUE(readBack(path).diagnostics.empty());
}

TEST_F(RiEncodingTest, ValuesMayPointAtTheWordItself) {
  // C programs write RiOption("rib", "format", &"binary", RI_NULL): the characters, not an RtString.
  RiOption("rib", "format", (RtPointer) & "binary", "compression", (RtPointer) & "gzip", RI_NULL);
  std::string path = outputPath(".rib");
  writeScene(path);
  EXPECT_TRUE(reportedErrors().empty());
  EXPECT_EQ(firstBytes(path, 2), "\x1f\x8b");
  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty());
  EXPECT_EQ(rb.requests.size(), 10u);
}

TEST_F(RiEncodingTest, AsciiFloatsRoundTripExactly) {
  const RtFloat values[] = {0.1f, 1.f / 3, 2.f / 3, 1e-38f, std::numeric_limits<float>::denorm_min(),
                            std::numeric_limits<float>::max(), 123456.789f, -0.f, 16777217.f,
                            std::nextafter(1.f, 2.f)};
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RiWorldBegin();
  for (RtFloat v : values) RiSphere(v, -v, v, 360, RI_NULL);
  RiWorldEnd();
  RiEnd();
  ReadBack rb = readBack(path);
  ASSERT_EQ(rb.requests.size(), std::size(values) + 3);
  for (size_t k = 0; k < std::size(values); ++k) {
    const auto sphere = rb.requests[k + 2].arg<rib::SphereArgs>();
    EXPECT_EQ(std::bit_cast<uint32_t>(sphere.radius()), std::bit_cast<uint32_t>(values[k])) << values[k];
    EXPECT_EQ(sphere.zmin(), -values[k]);
  }
}

}  // namespace
}  // namespace ribfarm::ri::test
