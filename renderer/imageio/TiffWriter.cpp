#include "renderer/imageio/TiffWriter.h"

#include <tiffio.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace ribfarm::imageio {
namespace {

constexpr uint32_t kRowsPerStrip = 32;
// libdeflate's fastest level: the image is written on one thread after the frame, and at
// libtiff's default (6) deflating took 3-7% of a small frame's instructions.
constexpr int kDeflateLevel = 1;

int bitsOf(PixelType type) {
  switch (type) {
    case PixelType::UInt8: return 8;
    case PixelType::UInt16: return 16;
    case PixelType::Float: break;
  }
  return 32;
}

// libtiff's first error for one file, kept instead of printed. Its module is the file's
// name or a function's, which the caller's message says better.
int keepFirstError(TIFF*, void* data, const char*, const char* format, va_list args) {
  auto* first = static_cast<std::string*>(data);
  if (first->empty()) {
    char text[512];
    std::vsnprintf(text, sizeof text, format, args);
    *first = text;
  }
  return 1;
}

int ignoreWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

bool setFields(TIFF* tiff, const ImageLayout& layout, const std::vector<Attribute>& attributes, PixelType type) {
  const bool alpha = layout.channels == 4;
  const bool integer = type != PixelType::Float;
  bool ok = TIFFSetField(tiff, TIFFTAG_IMAGEWIDTH, uint32_t(layout.width)) &&
            TIFFSetField(tiff, TIFFTAG_IMAGELENGTH, uint32_t(layout.height)) &&
            TIFFSetField(tiff, TIFFTAG_SAMPLESPERPIXEL, uint16_t(layout.channels)) &&
            TIFFSetField(tiff, TIFFTAG_BITSPERSAMPLE, uint16_t(bitsOf(type))) &&
            TIFFSetField(tiff, TIFFTAG_SAMPLEFORMAT, uint16_t(integer ? SAMPLEFORMAT_UINT : SAMPLEFORMAT_IEEEFP)) &&
            TIFFSetField(tiff, TIFFTAG_PHOTOMETRIC, uint16_t(PHOTOMETRIC_RGB)) &&
            TIFFSetField(tiff, TIFFTAG_PLANARCONFIG, uint16_t(PLANARCONFIG_CONTIG)) &&
            TIFFSetField(tiff, TIFFTAG_ORIENTATION, uint16_t(ORIENTATION_TOPLEFT)) &&
            TIFFSetField(tiff, TIFFTAG_COMPRESSION, uint16_t(COMPRESSION_ADOBE_DEFLATE)) &&
            TIFFSetField(tiff, TIFFTAG_ZIPQUALITY, kDeflateLevel) &&
            TIFFSetField(tiff, TIFFTAG_PREDICTOR, uint16_t(integer ? PREDICTOR_HORIZONTAL : PREDICTOR_FLOATINGPOINT)) &&
            TIFFSetField(tiff, TIFFTAG_ROWSPERSTRIP, std::min(kRowsPerStrip, uint32_t(layout.height)));
  if (alpha) {
    const uint16_t extra[] = {EXTRASAMPLE_ASSOCALPHA};
    ok = ok && TIFFSetField(tiff, TIFFTAG_EXTRASAMPLES, uint16_t(1), extra);
  }
  // A window of a larger frame, as the image library says it: its origin in pixels at a
  // resolution of one, and the frame's size in Pixar's tags.
  const int fullWidth = layout.fullWidth > 0 ? layout.fullWidth : layout.width;
  const int fullHeight = layout.fullHeight > 0 ? layout.fullHeight : layout.height;
  if (layout.x != 0 || layout.y != 0 || fullWidth != layout.width || fullHeight != layout.height) {
    ok = ok && TIFFSetField(tiff, TIFFTAG_XRESOLUTION, 1.0f) && TIFFSetField(tiff, TIFFTAG_YRESOLUTION, 1.0f) &&
         TIFFSetField(tiff, TIFFTAG_RESOLUTIONUNIT, uint16_t(RESUNIT_NONE)) &&
         TIFFSetField(tiff, TIFFTAG_XPOSITION, float(layout.x)) && TIFFSetField(tiff, TIFFTAG_YPOSITION, float(layout.y)) &&
         TIFFSetField(tiff, TIFFTAG_PIXAR_IMAGEFULLWIDTH, uint32_t(fullWidth)) &&
         TIFFSetField(tiff, TIFFTAG_PIXAR_IMAGEFULLLENGTH, uint32_t(fullHeight));
  }
  for (const Attribute& a : attributes)
    if (const std::string* s = std::get_if<std::string>(&a.value); s && a.name == "Software")
      ok = ok && TIFFSetField(tiff, TIFFTAG_SOFTWARE, s->c_str());
  return ok;
}

}  // namespace

bool namesTiff(const std::string& format) {
  std::string name = format;
  if (const std::string extension = std::filesystem::path(format).extension().string(); !extension.empty())
    name = extension.substr(1);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return name == "tif" || name == "tiff";
}

bool tiffWriterTakes(const ImageLayout& layout, const std::vector<Attribute>& attributes) {
  static const std::vector<std::string> rgb = {"R", "G", "B"}, rgba = {"R", "G", "B", "A"};
  const bool colour = (layout.channels == 3 && layout.channelNames == rgb && layout.alphaChannel < 0) ||
                      (layout.channels == 4 && layout.channelNames == rgba && layout.alphaChannel == 3);
  return colour && layout.zChannel < 0 && layout.width > 0 && layout.height > 0 &&
         std::none_of(attributes.begin(), attributes.end(), [](const Attribute& a) { return std::holds_alternative<Matrix44>(a.value); });
}

WriteResult writeTiff(const std::string& path, const ImageLayout& layout, const std::vector<Attribute>& attributes,
                      PixelType type, const void* pixels) {
  std::string error;
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options, keepFirstError, &error);
  TIFFOpenOptionsSetWarningHandlerExtR(options, ignoreWarning, nullptr);
  errno = 0;
  TIFF* tiff = TIFFOpenExt(path.c_str(), "w", options);
  TIFFOpenOptionsFree(options);
  // What the system said (a full disk, a missing folder) is what a user needs; libtiff's
  // own words say which step failed.
  auto why = [&](int systemError) {
    const std::string system = systemError ? std::strerror(systemError) : "";
    if (error.empty()) return system.empty() ? std::string("libtiff failed") : system;
    return system.empty() ? error : system + " (" + error + ")";
  };
  if (!tiff) return {why(errno), false};

  bool ok = setFields(tiff, layout, attributes, type);
  const size_t rowBytes = size_t(layout.width) * size_t(layout.channels) * size_t(bitsOf(type) / 8);
  // Whole strips, which libtiff compresses with libdeflate (several times zlib's speed, which
  // it falls back to for rows written one at a time). Its predictors work in place: each strip
  // is copied first.
  const uint32_t rowsPerStrip = std::min(kRowsPerStrip, uint32_t(layout.height));
  std::vector<unsigned char> strip(rowBytes * rowsPerStrip);
  for (uint32_t y = 0, index = 0; ok && y < uint32_t(layout.height); y += rowsPerStrip, ++index) {
    const size_t bytes = rowBytes * std::min(rowsPerStrip, uint32_t(layout.height) - y);
    const auto* from = static_cast<const unsigned char*>(pixels) + size_t(y) * rowBytes;
    std::copy(from, from + bytes, strip.begin());
    ok = TIFFWriteEncodedStrip(tiff, index, strip.data(), tmsize_t(bytes)) != -1;
  }
  ok = ok && TIFFFlush(tiff) == 1;
  const int systemError = errno;
  TIFFClose(tiff);
  if (!ok) return {why(systemError), true};
  return {};
}

}  // namespace ribfarm::imageio
