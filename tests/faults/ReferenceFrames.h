#pragma once
// The job every fault case renders (a small bucketed animation) and its frames as a
// single-process ribrender writes them; a farm's frames are checked against them pixel for
// pixel. They are rendered once per scene and kept (the cases run as parallel processes).
#include <string>
#include <vector>

namespace ribfarm::faults {

struct FaultScene {
  int frames = 12, width = 96, height = 72, samples = 12;
  std::string buckets = "2x2";
};

class ReferenceFrames {
 public:
  // The frames of `scene` in a folder of `cacheDir` named by the scene and the ribrender
  // binary, rendered with it unless an earlier run of the same binary left them. Throws std::runtime_error on failure.
  ReferenceFrames(const FaultScene& scene, const std::string& cacheDir);

  const std::string& rib() const { return rib_; }
  const FaultScene& scene() const { return scene_; }
  // Frames missing from `outDir` or not bit-identical to the reference, one line each.
  std::vector<std::string> lostFrames(const std::string& outDir) const;

 private:
  FaultScene scene_;
  std::string dir_, rib_;
};

}  // namespace ribfarm::faults
