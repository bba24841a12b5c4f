#include "tests/thesis/ThesisTestSupport.h"

#include <unistd.h>

#include <memory>

#include "renderer/rib/RibReader.h"

namespace ribfarm::thesis::test {

using rib::Request;
using rib::RequestId;

namespace {

struct Collect : rib::RequestHandler {
  Requests& out;
  explicit Collect(Requests& o) : out(o) {}
  void request(const Request& r) override { out.all.push_back(r); }
};

}  // namespace

Requests readRib(const std::string& path) {
  Requests out;
  Collect handler(out);
  rib::RibReader reader(handler, [&](const rib::Diagnostic& d) { out.diagnostics.push_back(d); });
  EXPECT_TRUE(reader.readFile(path)) << path;
  return out;
}

std::vector<std::vector<Request>> framesOf(const Requests& rib) {
  std::vector<std::vector<Request>> out;
  for (const Request& r : rib.all) {
    if (r.id == RequestId::FrameBegin) out.emplace_back();
    if (!out.empty()) out.back().push_back(r);
  }
  return out;
}

const Request* find(const std::vector<Request>& requests, RequestId id) {
  for (const Request& r : requests) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

state::Matrix4 worldToCamera(const std::vector<Request>& frame) {
  state::Matrix4 m;
  for (const Request& r : frame) {
    if (r.id == RequestId::WorldBegin) break;
    if (r.id == RequestId::Identity) m = state::Matrix4();
    if (r.id == RequestId::Rotate) {
      const auto rotate = r.arg<rib::RotateArgs>();
      m = state::rotateMatrix(rotate.angle(), rotate.dx(), rotate.dy(), rotate.dz()) * m;
    }
    if (r.id == RequestId::Translate) {
      const auto translate = r.arg<rib::TranslateArgs>();
      m = state::translateMatrix(translate.dx(), translate.dy(), translate.dz()) * m;
    }
  }
  return m;
}

void ThesisTest::SetUp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  dir_ = std::filesystem::path(::testing::TempDir()) /
         ("thesis_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir_);
}

void ThesisTest::TearDown() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

SceneSummary ThesisTest::write(SceneOptions options) {
  options.outputDir = dir_.string();
  return writeThesisScene(options);
}

}  // namespace ribfarm::thesis::test
