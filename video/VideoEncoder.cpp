#include "video/VideoEncoder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <mutex>

#include "video/VideoError.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace ribfarm::video {
namespace {

constexpr int kMaxSide = 16384;  // libx264's limit; no frame of ours comes near it

// x264's preset names, checked up front: x264 itself only says "Error setting preset".
constexpr std::array<std::string_view, 10> kX264Presets = {
    "ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow", "placebo"};

std::string describe(const std::string& path, const std::string& what) {
  std::string message = path;
  message.append(": ").append(what);
  return message;
}

// What each codec needs from libavcodec and libswscale.
struct CodecSetup {
  const char* encoderName;
  AVPixelFormat pixelFormat;
  bool subsampled;      // 4:2:0 chroma: needs even sizes
  int swsMatrix;        // RGB -> YUV matrix (unused for RGB formats)
  AVColorSpace matrix;  // how the file tags that matrix
  AVColorRange range;
};

CodecSetup setupFor(Codec codec) {
  switch (codec) {
    case Codec::Mjpeg:
      // JPEG (JFIF) is full-range BT.601 by definition; decoders assume it whatever the tag.
      return {"mjpeg", AV_PIX_FMT_YUVJ420P, true, SWS_CS_ITU601, AVCOL_SPC_BT470BG, AVCOL_RANGE_JPEG};
    case Codec::Ffv1:
      return {"ffv1", AV_PIX_FMT_BGR0, false, SWS_CS_ITU709, AVCOL_SPC_RGB, AVCOL_RANGE_JPEG};
    case Codec::H264:
    case Codec::FromContainer:
      break;
  }
  return {"libx264", AV_PIX_FMT_YUV420P, true, SWS_CS_ITU709, AVCOL_SPC_BT709, AVCOL_RANGE_MPEG};
}

const char* muxerFor(Container c) {
  switch (c) {
    case Container::Avi: return "avi";
    case Container::Matroska: return "matroska";
    case Container::Mp4:
    case Container::FromExtension:
      break;
  }
  return "mp4";
}

uint8_t toByte(float v) {
  // NaN and out-of-range values clamp rather than wrap.
  float c = std::isnan(v) ? 0.f : std::clamp(v, 0.f, 1.f);
  return static_cast<uint8_t>(std::lround(c * 255.f));
}

}  // namespace

struct VideoEncoder::Impl {
  std::string path;
  ResolvedFormat format{};
  int width = 0, height = 0, codedWidth = 0, codedHeight = 0;
  int mjpegQuality = 0;  // lambda for MJPEG frames, 0 otherwise
  AVFormatContext* muxer = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* converter = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::vector<uint8_t> staging;  // the coded-size RGB frame handed to libswscale
  int64_t framesWritten = 0;
  bool fileCreated = false;

  ~Impl() { release(); }

  void release() {
    sws_freeContext(converter);
    converter = nullptr;
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&encoder);
    if (muxer) {
      if (muxer->pb) avio_closep(&muxer->pb);
      avformat_free_context(muxer);
      muxer = nullptr;
    }
    stream = nullptr;
  }

  void check(int result, const std::string& step) const {
    if (result < 0) throwAvError(path, step, result);
  }

  // Sends one frame (nullptr: end of stream) and writes every packet the encoder returns.
  void encode(AVFrame* input) {
    std::string frameStep = input ? "encoding frame " + std::to_string(framesWritten) : std::string("flushing the encoder");
    check(avcodec_send_frame(encoder, input), frameStep);
    for (;;) {
      int got = avcodec_receive_packet(encoder, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, frameStep);
      // Each packet lasts one frame: 1 in the codec's time base of 1/fps.
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(muxer, packet), "writing a packet");
    }
  }

  void encodeStaging() {
    check(av_frame_make_writable(frame), "preparing frame " + std::to_string(framesWritten));
    const uint8_t* source[1] = {staging.data()};
    int stride[1] = {codedWidth * 3};
    sws_scale(converter, source, stride, 0, codedHeight, frame->data, frame->linesize);
    frame->pts = framesWritten;
    frame->quality = mjpegQuality;
    encode(frame);
    ++framesWritten;
  }

  // Repeats the last column and row into the padding of a 4:2:0 frame.
  void padStaging() {
    size_t rowBytes = size_t(codedWidth) * 3;
    if (codedWidth > width) {
      for (int y = 0; y < height; ++y) {
        uint8_t* row = staging.data() + size_t(y) * rowBytes;
        std::copy_n(row + size_t(width - 1) * 3, 3, row + size_t(width) * 3);
      }
    }
    if (codedHeight > height) {
      std::copy_n(staging.data() + size_t(height - 1) * rowBytes, rowBytes, staging.data() + size_t(height) * rowBytes);
    }
  }

  void checkFrame(int w, int h, size_t values, size_t perPixel) const {
    if (!encoder) throw VideoError(describe(path.empty() ? "video" : path, "append() without an open video"));
    if (w != width || h != height) {
      std::string what = "frame " + std::to_string(framesWritten) + " is ";
      what.append(std::to_string(w)).append("x").append(std::to_string(h)).append(", the video is ");
      what.append(std::to_string(width)).append("x").append(std::to_string(height));
      throw VideoError(describe(path, what));
    }
    if (values != size_t(w) * size_t(h) * perPixel) {
      std::string what = "frame " + std::to_string(framesWritten) + " has ";
      what.append(std::to_string(values)).append(" values, ").append(std::to_string(w)).append("x");
      what.append(std::to_string(h)).append(" needs ").append(std::to_string(size_t(w) * size_t(h) * perPixel));
      throw VideoError(describe(path, what));
    }
  }
};

VideoEncoder::VideoEncoder() : impl_(std::make_unique<Impl>()) {}

VideoEncoder::~VideoEncoder() {
  if (isOpen()) abandon();
}

void VideoEncoder::open(const std::string& path, int width, int height, const VideoOptions& options) {
  if (isOpen()) throw VideoError(describe(impl_->path, "open() while the video is still open"));
  // libx264 and libavformat report through av_log; keep their chatter to errors.
  static std::once_flag quiet;
  std::call_once(quiet, [] { av_log_set_level(AV_LOG_ERROR); });

  auto impl = std::make_unique<Impl>();
  Impl& v = *impl;
  v.path = path;
  v.format = resolveFormat(path, options);
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
    std::string what = "frame size " + std::to_string(width);
    what.append("x").append(std::to_string(height)).append(" is outside 1..").append(std::to_string(kMaxSide));
    throw VideoError(describe(path, what));
  }
  if (v.format.codec == Codec::H264 && std::find(kX264Presets.begin(), kX264Presets.end(), options.preset) == kX264Presets.end()) {
    throw VideoError(describe(path, "\"" + options.preset + "\" is not an x264 preset (ultrafast .. veryslow, placebo)"));
  }
  if (options.crf < 0 || options.crf > 51) throw VideoError(describe(path, "CRF " + std::to_string(options.crf) + " is outside 0..51"));
  if (options.mjpegQscale < 2 || options.mjpegQscale > 31) {
    throw VideoError(describe(path, "MJPEG qscale " + std::to_string(options.mjpegQscale) + " is outside 2..31"));
  }
  CodecSetup setup = setupFor(v.format.codec);
  v.width = width;
  v.height = height;
  v.codedWidth = setup.subsampled ? (width + 1) & ~1 : width;
  v.codedHeight = setup.subsampled ? (height + 1) & ~1 : height;

  v.check(avformat_alloc_output_context2(&v.muxer, nullptr, muxerFor(v.format.container), path.c_str()),
          std::string("setting up the ") + muxerFor(v.format.container) + " muxer");
  const AVCodec* codec = avcodec_find_encoder_by_name(setup.encoderName);
  if (!codec) throw VideoError(describe(path, std::string("this FFmpeg has no ") + setup.encoderName + " encoder"));
  v.stream = avformat_new_stream(v.muxer, nullptr);
  v.encoder = avcodec_alloc_context3(codec);
  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (!v.stream || !v.encoder || !v.frame || !v.packet) v.check(AVERROR(ENOMEM), "allocating the encoder");

  AVRational rate = av_d2q(options.fps, 100000);
  AVCodecContext* e = v.encoder;
  e->width = v.codedWidth;
  e->height = v.codedHeight;
  e->time_base = av_inv_q(rate);
  e->framerate = rate;
  e->pix_fmt = setup.pixelFormat;
  e->sample_aspect_ratio = AVRational{1, 1};
  e->color_primaries = AVCOL_PRI_BT709;
  e->color_trc = AVCOL_TRC_BT709;
  e->colorspace = setup.matrix;
  e->color_range = setup.range;
  if (v.muxer->oformat->flags & AVFMT_GLOBALHEADER) e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (v.format.codec == Codec::H264) {
    v.check(av_opt_set(e->priv_data, "preset", options.preset.c_str(), 0), "setting the x264 preset");
    v.check(av_opt_set_double(e->priv_data, "crf", options.crf, 0), "setting the x264 CRF");
  } else if (v.format.codec == Codec::Mjpeg) {
    e->flags |= AV_CODEC_FLAG_QSCALE;
    e->global_quality = v.mjpegQuality = FF_QP2LAMBDA * options.mjpegQscale;
  }
  v.check(avcodec_open2(e, codec, nullptr), std::string("opening the ") + setup.encoderName + " encoder");
  v.check(avcodec_parameters_from_context(v.stream->codecpar, e), "describing the video stream");
  v.stream->time_base = e->time_base;  // a hint; the muxer may choose its own in write_header
  v.stream->avg_frame_rate = rate;
  v.stream->r_frame_rate = rate;

  v.frame->format = e->pix_fmt;
  v.frame->width = e->width;
  v.frame->height = e->height;
  v.check(av_frame_get_buffer(v.frame, 0), "allocating the frame");
  v.converter = sws_getContext(v.codedWidth, v.codedHeight, AV_PIX_FMT_RGB24, v.codedWidth, v.codedHeight, setup.pixelFormat,
                               SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr, nullptr, nullptr);
  if (!v.converter) throw VideoError(describe(path, "libswscale cannot convert RGB24 to the codec's pixel format"));
  bool fullRange = setup.range == AVCOL_RANGE_JPEG;
  sws_setColorspaceDetails(v.converter, sws_getCoefficients(setup.swsMatrix), 1, sws_getCoefficients(setup.swsMatrix),
                           fullRange ? 1 : 0, 0, 1 << 16, 1 << 16);
  v.staging.assign(size_t(v.codedWidth) * size_t(v.codedHeight) * 3, 0);

  v.check(avio_open(&v.muxer->pb, path.c_str(), AVIO_FLAG_WRITE), "opening the file for writing");
  v.fileCreated = true;
  impl_ = std::move(impl);  // from here on a failure leaves a file that abandon() removes
  AVDictionary* muxerOptions = nullptr;
  if (v.format.container == Container::Mp4) av_dict_set(&muxerOptions, "movflags", "+faststart", 0);
  int header = avformat_write_header(v.muxer, &muxerOptions);
  av_dict_free(&muxerOptions);
  v.check(header, "writing the header");
}

void VideoEncoder::append(const Rgb8Pixels& f) {
  Impl& v = *impl_;
  v.checkFrame(f.width, f.height, f.rgb.size(), 3);
  size_t rowBytes = size_t(v.width) * 3, codedRowBytes = size_t(v.codedWidth) * 3;
  for (int y = 0; y < v.height; ++y) {
    std::copy_n(f.rgb.data() + size_t(y) * rowBytes, rowBytes, v.staging.data() + size_t(y) * codedRowBytes);
  }
  v.padStaging();
  v.encodeStaging();
}

void VideoEncoder::append(const RgbaFloatPixels& f) {
  Impl& v = *impl_;
  v.checkFrame(f.width, f.height, f.rgba.size(), 4);
  for (int y = 0; y < v.height; ++y) {
    const float* in = f.rgba.data() + size_t(y) * size_t(v.width) * 4;
    uint8_t* out = v.staging.data() + size_t(y) * size_t(v.codedWidth) * 3;
    for (int x = 0; x < v.width; ++x) {
      for (int c = 0; c < 3; ++c) out[x * 3 + c] = toByte(in[x * 4 + c]);
    }
  }
  v.padStaging();
  v.encodeStaging();
}

void VideoEncoder::finish() {
  Impl& v = *impl_;
  if (!v.encoder) throw VideoError(describe(v.path.empty() ? "video" : v.path, "finish() without an open video"));
  if (v.framesWritten == 0) throw VideoError(describe(v.path, "no frames were appended"));
  v.encode(nullptr);
  v.check(av_write_trailer(v.muxer), "writing the trailer");
  v.check(avio_closep(&v.muxer->pb), "closing the file");
  v.release();
  v.fileCreated = false;
}

void VideoEncoder::abandon() {
  Impl& v = *impl_;
  v.release();
  if (v.fileCreated) {
    std::error_code ignored;  // nothing more to say if the partial file is already gone
    std::filesystem::remove(v.path, ignored);
    v.fileCreated = false;
  }
}

bool VideoEncoder::isOpen() const { return impl_->encoder != nullptr || impl_->fileCreated; }
int VideoEncoder::framesWritten() const { return static_cast<int>(impl_->framesWritten); }
const std::string& VideoEncoder::path() const { return impl_->path; }
int VideoEncoder::codedWidth() const { return impl_->codedWidth; }
int VideoEncoder::codedHeight() const { return impl_->codedHeight; }
ResolvedFormat VideoEncoder::format() const { return impl_->format; }

}  // namespace ribfarm::video
