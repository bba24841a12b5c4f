#pragma once
// A video from frame image files, in the order given (what `ribfarm encode` does).
#include <string>
#include <vector>

#include "video/VideoOptions.h"

namespace ribfarm::video {

struct EncodeResult {
  int frames = 0;
  int codedWidth = 0, codedHeight = 0;
  ResolvedFormat format{};
};

// Reads each file through OpenImageIO and appends it; every frame must have the first one's
// size. Throws VideoError (the output is then removed).
EncodeResult encodeFrames(const std::vector<std::string>& files, const std::string& output, const VideoOptions& options = {});

}  // namespace ribfarm::video
