// RiBegin("ribfarm://HOST:PORT"): a program written against the RenderMan C API streams its
// RIB to a real coordinator on loopback, which renders it like ribrender renders the same
// calls written to a file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "client/ri/ri.h"
#include "tests/support/farm/FarmHarness.h"

using namespace ribfarm::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

// Two frames of a lit sphere on a plane, the sphere moving.
void emitScene(const std::string& target) {
  RiBegin(const_cast<RtToken>(target.c_str()));
  RiFormat(40, 30, 1);
  RtFloat fov = 40;
  RiProjection(RI_PERSPECTIVE, RI_FOV, &fov, RI_NULL);
  for (int f = 1; f <= 2; ++f) {
    RiFrameBegin(f);
    const std::string name = "ri." + std::to_string(f) + ".tif";
    RiDisplay(const_cast<RtToken>(name.c_str()), RI_FILE, RI_RGBA, RI_NULL);
    RiTranslate(0, 0, 5);
    RiWorldBegin();
    RtPoint from{1, 2, -1}, to{0, 0, 0};
    RiLightSource(RI_DISTANTLIGHT, RI_FROM, from, RI_TO, to, RI_NULL);
    RiSurface(RI_MATTE, RI_NULL);
    RiTranslate(-0.5f + 0.5f * float(f), 0, 0);
    RiSphere(1, -1, 1, 360, RI_NULL);
    RiWorldEnd();
    RiFrameEnd();
  }
  RiEnd();
}

}  // namespace

TEST(FarmRi, RiBeginStreamsToTheCoordinator) {
  FarmHarness farm;
  farm.startCoordinator({"--rib-port", "0", "--stream-out", farm.dir() + "/streams"});
  farm.startWorker();
  const std::string port = farm.ribPort();
  ASSERT_NE(port, "");
  emitScene("ribfarm://127.0.0.1:" + port);
  EXPECT_EQ(RiLastError, RIE_NOERROR);
  auto status = farm.waitJob(1, 60s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "done") << status->error();
  EXPECT_EQ(status->frames_done(), 2);

  const std::string rib = farm.dir() + "/same.rib";
  emitScene(rib);
  ASSERT_TRUE(renderWithRibrender(rib, farm.dir() + "/ref"));
  for (const char* name : {"ri.1.tif", "ri.2.tif"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(samePixels(farm.dir() + "/ref/" + name, farm.dir() + "/streams/" + name), "");
  }
}
