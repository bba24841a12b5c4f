#include "tests/video/VideoTestSupport.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace ribfarm::video::test {

FrameImage syntheticFrame(int width, int height, int index) {
  FrameImage f{width, height, std::vector<uint8_t>(size_t(width) * size_t(height) * 3)};
  // The frame number in binary, bit 7 first, as 8 blocks along the top that brighten or
  // darken the gradients: a change of luma only, which 4:2:0 chroma keeps intact.
  int block = std::clamp(width / 8, 1, 16);
  auto bitShift = [&](int x, int y) {
    if (y >= block || x >= 8 * block) return 0;
    return (index >> (7 - x / block)) & 1 ? 40 : -40;
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // Red is a triangle wave moving right with the index, green a vertical ramp, blue a
      // diagonal wave drifting with the index.
      double t = double((x + 3 * index) % (2 * width)) / width;
      double channel[3] = {255 * (t <= 1 ? t : 2 - t), y * 255.0 / std::max(1, height - 1),
                           128 + 100 * std::sin(0.05 * (x + y) + 0.3 * index)};
      uint8_t* p = &f.rgb[(size_t(y) * size_t(width) + size_t(x)) * 3];
      for (int c = 0; c < 3; ++c) p[c] = uint8_t(std::clamp(int(channel[c]) + bitShift(x, y), 0, 255));
    }
  }
  return f;
}

ScratchDir::ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  dir_ = std::filesystem::path(::testing::TempDir()) /
         ("video_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

void writeImage(const std::string& path, const FrameImage& image) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, image.rgb.data())) << out->geterror();
  out->close();
}

Probe probe(const std::string& path) {
  std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                        "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames,color_space,"
                        "color_primaries,color_transfer,color_range:format=duration -of json '" + path + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  Probe p;
  if (!pipe) {
    ADD_FAILURE() << "cannot run ffprobe";
    return p;
  }
  std::string text;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe.get())) text.append(buffer, n);
  auto json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.contains("streams") || json["streams"].empty()) {
    ADD_FAILURE() << "ffprobe gave no video stream for " << path << ": " << text;
    return p;
  }
  const auto& s = json["streams"][0];
  auto str = [&](const char* key) { return s.contains(key) ? s[key].get<std::string>() : std::string(); };
  p.codec = str("codec_name");
  p.pixelFormat = str("pix_fmt");
  p.frameRate = str("r_frame_rate");
  p.colorSpace = str("color_space");
  p.colorPrimaries = str("color_primaries");
  p.colorTransfer = str("color_transfer");
  p.colorRange = str("color_range");
  p.width = s.value("width", 0);
  p.height = s.value("height", 0);
  p.frames = std::stoi(s.value("nb_read_frames", std::string("0")));
  p.duration = std::stod(json["format"].value("duration", std::string("0")));
  return p;
}

std::vector<FrameImage> decodeVideo(const std::string& path) {
  std::vector<FrameImage> frames;
  AVFormatContext* input = nullptr;
  if (avformat_open_input(&input, path.c_str(), nullptr, nullptr) < 0) {
    ADD_FAILURE() << "cannot open " << path;
    return frames;
  }
  std::unique_ptr<AVFormatContext*, void (*)(AVFormatContext**)> closeInput(&input, avformat_close_input);
  EXPECT_GE(avformat_find_stream_info(input, nullptr), 0);
  const AVCodec* codec = nullptr;
  int stream = av_find_best_stream(input, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (stream < 0) {
    ADD_FAILURE() << "no video stream in " << path;
    return frames;
  }
  AVCodecContext* decoder = avcodec_alloc_context3(codec);
  std::unique_ptr<AVCodecContext*, void (*)(AVCodecContext**)> freeDecoder(&decoder, avcodec_free_context);
  avcodec_parameters_to_context(decoder, input->streams[stream]->codecpar);
  EXPECT_GE(avcodec_open2(decoder, codec, nullptr), 0);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto takeFrames = [&] {
    while (avcodec_receive_frame(decoder, frame) >= 0) {
      FrameImage image{frame->width, frame->height, std::vector<uint8_t>(size_t(frame->width) * size_t(frame->height) * 3)};
      SwsContext* sws = sws_getContext(frame->width, frame->height, AVPixelFormat(frame->format), frame->width, frame->height,
                                       AV_PIX_FMT_RGB24, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
      // The matrix and range the file says (JPEG frames: BT.601 full range).
      int matrix = frame->colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_ITU601;
      int fullRange = frame->color_range == AVCOL_RANGE_JPEG || frame->format == AV_PIX_FMT_YUVJ420P;
      sws_setColorspaceDetails(sws, sws_getCoefficients(matrix), fullRange, sws_getCoefficients(matrix), 1, 0, 1 << 16, 1 << 16);
      uint8_t* out[1] = {image.rgb.data()};
      int stride[1] = {frame->width * 3};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, out, stride);
      sws_freeContext(sws);
      frames.push_back(std::move(image));
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(input, packet) >= 0) {
    if (packet->stream_index == stream) {
      EXPECT_GE(avcodec_send_packet(decoder, packet), 0);
      takeFrames();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(decoder, nullptr);
  takeFrames();
  av_frame_free(&frame);
  av_packet_free(&packet);
  return frames;
}

double psnr(const FrameImage& source, const FrameImage& decoded) {
  if (decoded.width < source.width || decoded.height < source.height) return 0;
  double squared = 0;
  for (int y = 0; y < source.height; ++y) {
    for (int x = 0; x < source.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        double d = double(source.rgb[(size_t(y) * size_t(source.width) + size_t(x)) * 3 + size_t(c)]) -
                   double(decoded.rgb[(size_t(y) * size_t(decoded.width) + size_t(x)) * 3 + size_t(c)]);
        squared += d * d;
      }
    }
  }
  double mse = squared / (double(source.width) * source.height * 3);
  if (mse == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace ribfarm::video::test
