// parse -> write -> parse gives the identical request sequence, for every encoding, on the
// project's corpus and on real RIB files written by others.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "renderer/rib/RibWriter.h"
#include "tests/rib/RecordingHandler.h"
#include "tests/support/SharedFiles.h"

namespace ribfarm::rib {
namespace {

namespace fs = std::filesystem;
using testing::parse;

std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const char* dir : {RIBFARM_SOURCE_DIR "/scenes/corpus", RIBFARM_SHARED_DIR "/ribs"}) {
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.path().extension() == ".rib") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string write(const std::vector<Request>& requests, WriterOptions options) {
  std::string out;
  RibWriter w([&](const char* d, size_t n) { out.append(d, n); return true; }, options);
  for (const auto& r : requests) w.request(r);
  EXPECT_TRUE(w.close());
  return out;
}

void expectSame(const std::vector<Request>& a, const std::vector<Request>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(a[k].sameAs(b[k])) << what << ": request " << k << " (" << a[k].name() << ")";
}

TEST(RoundTrip, IndentationStopsGrowingSixteenBlocksDeep) {
  std::vector<Request> requests(40);
  for (Request& r : requests) r.id = RequestId::AttributeBegin;
  const std::string out = write(requests, {});
  EXPECT_NE(out.find("\n" + std::string(30, ' ') + "AttributeBegin\n"), std::string::npos) << "15 blocks deep";
  EXPECT_EQ(out.find(std::string(34, ' ')), std::string::npos) << "nothing deeper than 16 blocks";
  EXPECT_TRUE(out.ends_with("\n" + std::string(32, ' ') + "AttributeBegin\n"));
}

TEST(RoundTrip, CorpusIsNotEmpty) {
  auto files = corpus();
  EXPECT_GE(files.size(), 3u);  // the project's own scenes/corpus
  RIBFARM_SKIP_WITHOUT_SHARED("ribs");
  EXPECT_GE(files.size(), 10u);  // with the real files of ../shared
}

class RoundTripFile : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTripFile, AsciiBinaryAndGzip) {
  auto original = parse(testing::readFileBytes(GetParam()), 0, GetParam());
  ASSERT_GT(original.requests.size(), 0u);
  for (WriterOptions o : {WriterOptions{RibEncoding::Ascii, false, true}, WriterOptions{RibEncoding::Binary, false, true},
                          WriterOptions{RibEncoding::Ascii, true, true}, WriterOptions{RibEncoding::Binary, true, true}}) {
    std::string bytes = write(original.requests, o);
    auto again = parse(bytes, 1021);
    std::string what = GetParam() + (o.encoding == RibEncoding::Binary ? " binary" : " ascii") + (o.gzip ? "+gzip" : "");
    // Re-reading what we wrote reports nothing the original did not.
    EXPECT_LE(again.diagnostics.size(), original.diagnostics.size()) << what << ::testing::PrintToString(again.messages());
    expectSame(original.requests, again.requests, what);
    // Writing is a fixed point: the second write is byte-identical to the first.
    EXPECT_EQ(write(again.requests, o), bytes) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, RoundTripFile, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<std::string>& file) {
                           std::string n = fs::path(file.param).stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n + "_" + std::to_string(file.index);
                         });

TEST(RoundTrip, CorpusCoversEveryRequest) {
  std::set<RequestId> seen;
  for (const auto& f : corpus())
    for (const auto& r : parse(testing::readFileBytes(f)).requests) seen.insert(r.id);
  std::vector<std::string> missing;
  for (int k = 0; k < kRequestCount; ++k)
    if (!seen.count(RequestId(k))) missing.emplace_back(requestName(RequestId(k)));
  EXPECT_TRUE(missing.empty()) << ::testing::PrintToString(missing);
}

TEST(RoundTrip, FloatsSurviveExactly) {
  Request r;
  r.id = RequestId::Polygon;
  Parameter p;
  p.token = p.name = "P";
  p.decl = *parseDeclaration("vertex point");
  p.value = FloatArray{0.1f, 1.0f / 3.0f, 1e-30f, 3.4e38f, -0.0f, 16777217.0f, 1e-45f, 123456.789f, 2.0f / 3.0f};
  r.params.push_back(p);
  for (auto enc : {RibEncoding::Ascii, RibEncoding::Binary}) {
    auto back = parse(write({r}, {enc, false, true}));
    ASSERT_EQ(back.requests.size(), 1u);
    const FloatArray& a = *r.params[0].floats();
    const FloatArray& b = *back.requests[0].params[0].floats();
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(std::bit_cast<uint32_t>(a[k]), std::bit_cast<uint32_t>(b[k])) << k;
  }
}

TEST(RoundTrip, CommentsAndStructureCommentsAreWritten) {
  std::string out;
  {
    RibWriter w([&](const char* d, size_t n) { out.append(d, n); return true; });
    RibReader reader(w, nullptr);
    std::string text = "##RenderMan RIB\n# hello\nWorldBegin\nWorldEnd\n";
    reader.feed(text.data(), text.size());
    reader.finish();
  }
  EXPECT_EQ(out, "##RenderMan RIB\n# hello\nWorldBegin\nWorldEnd\n");
}

TEST(RoundTrip, AsciiOutputIsIndentedAndReadable) {
  auto p = parse("WorldBegin AttributeBegin Surface \"plastic\" \"Kd\" 0.5 Sphere 1 -1 1 360 AttributeEnd WorldEnd");
  EXPECT_EQ(write(p.requests, {}),
            "WorldBegin\n  AttributeBegin\n    Surface \"plastic\" \"Kd\" [0.5]\n    Sphere 1 -1 1 360\n  AttributeEnd\nWorldEnd\n");
}

TEST(RoundTrip, WriterReportsAFailingSink) {
  RibWriter w([](const char*, size_t) { return false; });
  auto p = parse("WorldBegin\nWorldEnd\n");
  for (const auto& r : p.requests) w.request(r);
  EXPECT_FALSE(w.close());
  EXPECT_TRUE(w.failed());
}

}  // namespace
}  // namespace ribfarm::rib
