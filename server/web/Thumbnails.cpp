#include "server/web/Thumbnails.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <vector>

#include "farm/BlobHash.h"
#include "renderer/imageio/ImageModule.h"

namespace ribfarm::web {
namespace fs = std::filesystem;

Thumbnails::Thumbnails(std::string cacheDir) : cacheDir_(std::move(cacheDir)) {}

std::optional<std::string> Thumbnails::of(const std::string& image, std::string& why) {
  std::error_code ec;
  const auto size = fs::file_size(image, ec);
  const auto written = ec ? fs::file_time_type{} : fs::last_write_time(image, ec);
  if (ec) {
    why = image + ": " + ec.message();
    return std::nullopt;
  }
  const std::string key = image + "\n" + std::to_string(size) + "\n" + std::to_string(written.time_since_epoch().count());
  const std::string thumbnail = cacheDir_ + "/" + farm::hexOf(farm::blobHash(key)).substr(0, 32) + ".png";
  std::lock_guard lock(making_);
  if (!fs::exists(thumbnail)) {
    why = make(image, thumbnail);
    if (!why.empty()) return std::nullopt;
  }
  auto bytes = farm::readWholeFile(thumbnail);
  if (!bytes) why = thumbnail + ": cannot be read";
  return bytes;
}

std::string Thumbnails::make(const std::string& image, const std::string& thumbnail) {
  std::string why;
  auto picture = imageio::imageLibrary().readPicture(image, why);
  if (!picture) return image + ": " + (why.empty() ? "cannot be read" : why);
  const imageio::ImageLayout& in = picture->layout();
  if (in.width <= 0 || in.height <= 0 || in.channels <= 0) return image + ": has no pixels";
  const double scale = std::min(1.0, double(kLongestSide) / std::max(in.width, in.height));
  imageio::ImageLayout out;
  out.width = std::max(1, int(std::lround(in.width * scale)));
  out.height = std::max(1, int(std::lround(in.height * scale)));
  out.channels = 3;
  std::vector<float> pixel(size_t(in.channels));
  std::vector<unsigned char> rgb(size_t(out.width) * out.height * 3);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      picture->interpolate((x + 0.5f) * in.width / out.width, (y + 0.5f) * in.height / out.height, pixel.data());
      for (int c = 0; c < 3; ++c) {
        const float v = pixel[size_t(std::min(c, in.channels - 1))];
        // NaN (a broken file) shows as black like anything below 0.
        rgb[(size_t(y) * out.width + x) * 3 + c] = (unsigned char)(std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) * 255 + 0.5f : 0);
      }
    }
  std::error_code ec;
  fs::create_directories(cacheDir_, ec);
  const std::string partial = thumbnail + ".partial.png";
  const imageio::WriteResult w = imageio::imageLibrary().write(partial, "png", out, {}, imageio::PixelType::UInt8, rgb.data());
  if (!w.error.empty()) return thumbnail + ": " + w.error;
  fs::rename(partial, thumbnail, ec);
  return ec ? thumbnail + ": " + ec.message() : std::string();
}

}  // namespace ribfarm::web
