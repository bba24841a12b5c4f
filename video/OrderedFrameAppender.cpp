#include "video/OrderedFrameAppender.h"

#include <algorithm>

#include "video/VideoError.h"

namespace ribfarm::video {

OrderedFrameAppender::OrderedFrameAppender(std::string output, std::vector<int> frames, VideoOptions options)
    : output_(std::move(output)), frames_(std::move(frames)), options_(std::move(options)) {
  if (frames_.empty()) throw VideoError(output_ + ": a video needs at least one frame");
  std::vector<int> sorted = frames_;
  std::sort(sorted.begin(), sorted.end());
  auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end()) throw VideoError(output_ + ": frame " + std::to_string(*twice) + " is listed twice");
  resolveFormat(output_, options_);  // a bad name or option fails now, not at the first frame
}

OrderedFrameAppender::~OrderedFrameAppender() = default;

void OrderedFrameAppender::frameDone(int frame, const std::string& imagePath) {
  std::lock_guard lock(mutex_);
  if (failure_) return;  // the video already failed; later frames change nothing
  auto at = std::find(frames_.begin(), frames_.end(), frame);
  if (at == frames_.end()) throw VideoError(output_ + ": frame " + std::to_string(frame) + " is not part of this video");
  if (size_t(at - frames_.begin()) < next_ || waiting_.count(frame)) {
    throw VideoError(output_ + ": frame " + std::to_string(frame) + " was reported done twice");
  }
  waiting_.emplace(frame, imagePath);
  appendReady();
}

void OrderedFrameAppender::appendReady() {
  while (next_ < frames_.size()) {
    auto ready = waiting_.find(frames_[next_]);
    if (ready == waiting_.end()) return;
    int frame = ready->first;
    std::string imagePath = std::move(ready->second);
    waiting_.erase(ready);
    try {
      FrameImage image = readFrameImage(imagePath);
      if (!encoder_.isOpen()) encoder_.open(output_, image.width, image.height, options_);
      encoder_.append(image.pixels());
    } catch (const VideoError& e) {
      fail(output_ + ": frame " + std::to_string(frame) + ": " + e.what());
      throw VideoError(*failure_);
    }
    ++next_;
  }
}

void OrderedFrameAppender::frameFailed(int frame, const std::string& reason) {
  std::lock_guard lock(mutex_);
  if (failure_) return;
  fail(output_ + ": frame " + std::to_string(frame) + " failed: " + reason);
}

void OrderedFrameAppender::fail(std::string message) {
  failure_ = std::move(message);
  if (encoder_.isOpen()) encoder_.abandon();
}

void OrderedFrameAppender::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  if (!failure_ && next_ < frames_.size()) {
    fail(output_ + ": frame " + std::to_string(frames_[next_]) + " is missing; the video stops before it");
  }
  if (failure_) throw VideoError(*failure_);
  encoder_.finish();
  finished_ = true;
}

int OrderedFrameAppender::appended() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(next_);
}

std::optional<std::string> OrderedFrameAppender::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

}  // namespace ribfarm::video
