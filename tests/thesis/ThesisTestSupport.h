#pragma once
// What the thesis scene tests share: reading RIB back, cutting it into frames, running the
// project's commands, the camera transform a frame writes, and a scratch directory per test.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "renderer/rib/ArgumentViews.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/Request.h"
#include "scenes/thesis/ThesisScene.h"
#include "tests/support/ShellCommand.h"
#include "renderer/state/Transform.h"

namespace ribfarm::thesis::test {

struct Requests {
  std::vector<rib::Request> all;
  std::vector<rib::Diagnostic> diagnostics;
};
Requests readRib(const std::string& path);

// The requests of each frame, FrameBegin to FrameEnd.
std::vector<std::vector<rib::Request>> framesOf(const Requests& rib);

// The first request `id` in `requests`, or nullptr.
const rib::Request* find(const std::vector<rib::Request>& requests, rib::RequestId id);
// The first request of View's kind whose name argument is `name` (LightSource "luzdia"), or nullptr.
template <class View>
const rib::Request* findNamed(const std::vector<rib::Request>& requests, const std::string& name) {
  for (const rib::Request& r : requests) {
    if (r.id == View::id && r.arg<View>().name() == name) return &r;
  }
  return nullptr;
}

using ribfarm::test::runShell;

// The world-to-camera matrix of a frame: its transform requests before WorldBegin.
state::Matrix4 worldToCamera(const std::vector<rib::Request>& frame);

class ThesisTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  SceneSummary write(SceneOptions options);
  std::filesystem::path dir_;
};

}  // namespace ribfarm::thesis::test
