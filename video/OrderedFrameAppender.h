#pragma once
// Builds a video from frames that finish in any order, as a farm renders them: each frame is
// reported done (with its image file) or failed; every frame whose predecessors are all done
// is appended at once, so the video is complete moments after the last frame finishes.
// A failed frame, or one never reported, fails the video with a message naming the frame:
// the video never skips a frame. Safe to call from several threads.
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "video/VideoEncoder.h"

namespace ribfarm::video {

class OrderedFrameAppender {
 public:
  // frames: the frame numbers of the video in order (need not be contiguous: --frames 1-20,25).
  // The video is opened with the first frame's size.
  OrderedFrameAppender(std::string output, std::vector<int> frames, VideoOptions options = {});
  ~OrderedFrameAppender();  // an unfinished video is removed
  OrderedFrameAppender(const OrderedFrameAppender&) = delete;
  OrderedFrameAppender& operator=(const OrderedFrameAppender&) = delete;

  // Frame `frame` is finished and its image is in `imagePath`. Throws VideoError for a frame
  // that is not in the video or reported twice, or when appending fails (which also fails
  // the video).
  void frameDone(int frame, const std::string& imagePath);
  // Frame `frame` could not be rendered: the video fails and is removed.
  void frameFailed(int frame, const std::string& reason);
  // After the last report: finishes the video, or throws VideoError naming the first frame
  // missing (or the failure recorded before).
  void finish();

  // Frames appended so far.
  int appended() const;
  // Why the video failed, if it did.
  std::optional<std::string> failure() const;

 private:
  void appendReady();  // with mutex_ held
  void fail(std::string message);

  mutable std::mutex mutex_;
  std::string output_;
  std::vector<int> frames_;
  VideoOptions options_;
  std::map<int, std::string> waiting_;  // done but not yet appended: frame -> image path
  size_t next_ = 0;                     // index in frames_ of the next frame to append
  VideoEncoder encoder_;
  std::optional<std::string> failure_;
  bool finished_ = false;
};

}  // namespace ribfarm::video
