#pragma once
// Writes frames into a video file with FFmpeg's libraries, in process: libavcodec encodes,
// libswscale converts RGB to the codec's pixel format, libavformat muxes.
//
//   VideoEncoder video;
//   video.open("out/thesis.mp4", 600, 400, options);
//   for (each frame) video.append(pixels);
//   video.finish();   // flushes the encoder and writes the trailer
//
// Frame i is shown at i/fps for 1/fps: timestamps count frames in the codec's time base
// (1/fps) and are rescaled to whatever time base the muxer picks for the stream.
// Colour is tagged BT.709 (primaries and transfer; the sRGB-like values the renderer writes).
// Odd sizes: 4:2:0 codecs (H.264, MJPEG) need even sizes, so the frame is padded by one
// column or row repeating the last one; the file says the padded size. FFV1 (RGB) keeps the
// exact size. Every failure throws VideoError naming the file and the step.
#include <memory>
#include <string>

#include "video/FramePixels.h"
#include "video/VideoOptions.h"

namespace ribfarm::video {

class VideoEncoder {
 public:
  VideoEncoder();
  ~VideoEncoder();  // without finish(): the incomplete file is removed
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void open(const std::string& path, int width, int height, const VideoOptions& options = {});
  // Every frame must have the size given to open().
  void append(const Rgb8Pixels& frame);
  void append(const RgbaFloatPixels& frame);
  void finish();
  // Closes without a trailer and removes the file: the video is known to be incomplete.
  void abandon();

  bool isOpen() const;
  int framesWritten() const;
  const std::string& path() const;
  // The size stored in the file (the frame size, padded to even for 4:2:0 codecs).
  int codedWidth() const;
  int codedHeight() const;
  ResolvedFormat format() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ribfarm::video
