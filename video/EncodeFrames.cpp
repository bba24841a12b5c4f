#include "video/EncodeFrames.h"

#include "video/FramePixels.h"
#include "video/VideoEncoder.h"
#include "video/VideoError.h"

namespace ribfarm::video {

EncodeResult encodeFrames(const std::vector<std::string>& files, const std::string& output, const VideoOptions& options) {
  if (files.empty()) throw VideoError(output + ": no frame files given");
  VideoEncoder video;
  for (const std::string& file : files) {
    FrameImage image = readFrameImage(file);
    if (!video.isOpen()) video.open(output, image.width, image.height, options);
    try {
      video.append(image.pixels());
    } catch (const VideoError& e) {
      throw VideoError(std::string(e.what()) + " (" + file + ")");
    }
  }
  video.finish();
  return {video.framesWritten(), video.codedWidth(), video.codedHeight(), video.format()};
}

}  // namespace ribfarm::video
