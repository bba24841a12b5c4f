#include "video/VideoError.h"

extern "C" {
#include <libavutil/error.h>
}

namespace ribfarm::video {

void throwAvError(const std::string& path, const std::string& step, int averror) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(averror, text, sizeof text);
  std::string message = path;
  message.append(": ").append(step).append(": ").append(text);
  throw VideoError(message);
}

}  // namespace ribfarm::video
