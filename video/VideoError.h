#pragma once
// The one exception the video code throws: a message naming the file and the step that
// failed, with FFmpeg's own words (av_strerror) when FFmpeg reported it.
#include <stdexcept>
#include <string>

namespace ribfarm::video {

class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "PATH: STEP: <av_strerror text>" for an FFmpeg error code.
[[noreturn]] void throwAvError(const std::string& path, const std::string& step, int averror);

}  // namespace ribfarm::video
