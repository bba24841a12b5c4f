#pragma once
// Small PNG pictures of written frames for the web monitor's frame list, made with the image
// library (OpenImageIO) from the frame's first image file and kept in a cache directory under
// a name from the file's path, size and modification time: a frame is read once, however
// often the page shows it, and a rewritten file gets a new picture.
#include <mutex>
#include <optional>
#include <string>

namespace ribfarm::web {

class Thumbnails {
 public:
  static constexpr int kLongestSide = 160;

  explicit Thumbnails(std::string cacheDir);

  // The PNG's bytes for the image file `image`, or nullopt and `why`.
  std::optional<std::string> of(const std::string& image, std::string& why);

 private:
  std::string make(const std::string& image, const std::string& thumbnail);  // "" or why not

  std::string cacheDir_;
  std::mutex making_;  // one picture at a time: a page full of thumbnails does not read every frame at once
};

}  // namespace ribfarm::web
