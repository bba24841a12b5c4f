#pragma once
// A job's video hand-off, without sockets, clocks or files: when a job's frames are all
// written its video is finished (a failed frame fails the job, and its video goes), and what
// the video is begun with when its first frame of this run is written: every frame number
// in order, the scene's frame rate, and the frames written before a coordinator restart.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "server/JobBook.h"
#include "video/VideoOptions.h"

namespace ribfarm::server {

// What a job does next, from its frames as they stand.
enum class JobProgress {
  Continues,    // frames still run, more may arrive, or it has ended already
  FinishVideo,  // every frame is written and it asks for a video: the video first, then its end
  Ends,         // every frame ended: done, or failed by a frame or its error
};
JobProgress jobProgress(const JobRecord& job, const FrameTally& frames);

struct VideoStart {
  std::vector<int> frames;  // every frame's number, in order
  video::VideoOptions options;
  std::vector<std::pair<int, std::string>> written;  // other frames already written: number, image
};
// The video of `job`, begun as `frame` is written.
VideoStart videoStart(const JobEntry& job, int frame);
// The frame and image to begin the video with when every frame was written before this run
// (a restart) and none was appended since: the first frame, its first file ("" for none).
// `job` has frames.
std::pair<int, std::string> firstFrameImage(const JobEntry& job);

}  // namespace ribfarm::server
