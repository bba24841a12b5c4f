#pragma once
// A submitted RIB becomes frames: the stream is read once, cut by FrameSplitter into
// self-contained per-frame RIBs, and each frame gets the list of job files it needs. A RIB
// the reader finds errors in fails as a whole, with the reader's diagnostics
// ("FILE:LINE: REQUEST: message") as its error.
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "FrameScene.h"
#include "JobPaths.h"

namespace ribfarm::server {

struct IntakeFrame {
  int number = 0;
  std::string rib;
  std::vector<std::string> files;  // paths in the job's tree
  std::shared_ptr<const state::FrameScene> outputs;  // options only (FrameOutputs)
};

struct Intake {
  std::vector<IntakeFrame> frames;
  std::string error;  // empty when the job can run
  std::string log;    // every diagnostic, one a line
  // Job settings the RIB gives with Option "ribfarm" ("string name", "int priority",
  // "string buckets", "string outdir"), as text.
  std::map<std::string, std::string> options;
};

// `frames`: a FrameSelection text ("" for all). `tree` reads the job's attached files.
Intake readJob(const std::string& rib, const std::string& sourceName, const std::string& frames,
               const farm::TreeReader& tree);

// Tiles of a frame's crop window as `columns` x `rows` crop windows. Adjacent tiles share the
// same edge value, so their pixel ranges meet exactly and cover the window.
std::vector<std::array<float, 4>> tileCrops(const std::array<float, 4>& window, int columns, int rows);

}  // namespace ribfarm::server
