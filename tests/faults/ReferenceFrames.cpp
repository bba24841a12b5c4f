#include "tests/faults/ReferenceFrames.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tests/support/farm/FarmHarness.h"

namespace ribfarm::faults {
namespace fs = std::filesystem;

namespace {

std::string frameName(int f) {
  char name[32];
  std::snprintf(name, sizeof name, "frame.%04d.tif", f);
  return name;
}

}  // namespace

ReferenceFrames::ReferenceFrames(const FaultScene& scene, const std::string& cacheDir)
    : scene_(scene), rib_(test::animationRib(scene.frames, scene.width, scene.height, scene.samples)) {
  // Named by the scene and by the ribrender that rendered it: a rebuilt renderer may change
  // pixels, and its references must not be those of the binary before.
  const auto built = fs::last_write_time(RIBRENDER_BIN).time_since_epoch().count();
  char name[96];
  std::snprintf(name, sizeof name, "f%d-%dx%d-s%d-r%llx", scene.frames, scene.width, scene.height, scene.samples,
                static_cast<unsigned long long>(built));
  dir_ = cacheDir + "/" + name;
  if (fs::exists(dir_)) return;
  // Rendered aside and renamed into place whole, so a parallel case never sees half of it.
  const std::string scratch = dir_ + ".part" + std::to_string(getpid());
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const std::string path = scratch + "/scene.rib";
  std::ofstream(path, std::ios::binary) << rib_;
  if (!test::renderWithRibrender(path, scratch)) throw std::runtime_error("ribrender failed on " + path);
  std::error_code ec;
  fs::rename(scratch, dir_, ec);
  if (ec) fs::remove_all(scratch);  // another case got there first
}

std::vector<std::string> ReferenceFrames::lostFrames(const std::string& outDir) const {
  std::vector<std::string> lost;
  for (int f = 1; f <= scene_.frames; ++f) {
    const std::string got = outDir + "/" + frameName(f);
    if (!fs::exists(got)) {
      lost.push_back(got + ": missing");
      continue;
    }
    if (std::string why = test::samePixels(got, dir_ + "/" + frameName(f)); !why.empty())
      lost.push_back(got + ": " + why);
  }
  return lost;
}

}  // namespace ribfarm::faults
