#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/imageio/ImageModule.h"
#include "renderer/imageio/TiffWriter.h"
#include "renderer/imageio/WriteImage.h"

namespace ribfarm::imageio {
namespace {

namespace fs = std::filesystem;

class TiffWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tiffwriter-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

// A crop window's layout: a 7x5 window at (3, 2) of a 20x10 frame.
ImageLayout windowLayout(int channels) {
  ImageLayout layout;
  layout.width = 7;
  layout.height = 5;
  layout.channels = channels;
  layout.x = 3;
  layout.y = 2;
  layout.fullWidth = 20;
  layout.fullHeight = 10;
  layout.channelNames = {"R", "G", "B"};
  if (channels == 4) {
    layout.channelNames.push_back("A");
    layout.alphaChannel = 3;
  }
  return layout;
}

template <typename T>
std::vector<T> ramp(const ImageLayout& layout, double scale) {
  std::vector<T> values(size_t(layout.width) * size_t(layout.height) * size_t(layout.channels));
  for (size_t i = 0; i < values.size(); ++i) values[i] = T(std::fmod(double(i) * 37.0, scale));
  return values;
}

const std::vector<Attribute> kAttributes = {
    {"Software", std::string("ribfarm test")}, {"ribfarm:frame", 7}, {"ribfarm:render_seconds", 1.5f}};

struct ReadBack {
  OIIO::ImageSpec spec;
  std::vector<unsigned char> bytes;
};

ReadBack readWithOpenImageIO(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  ReadBack r{in->spec(), {}};
  r.bytes.resize(r.spec.image_bytes());
  EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, r.spec.format, r.bytes.data())) << in->geterror();
  return r;
}

TEST_F(TiffWriterTest, AColourTiffIsWrittenWithoutTheImageModule) {
  const ImageLayout layout = windowLayout(4);
  const auto pixels = ramp<uint8_t>(layout, 256);
  const WriteResult result = writeImage(file("window.tif"), file("window.tif"), layout, kAttributes, PixelType::UInt8, pixels.data());
  ASSERT_EQ(result.error, "");
  EXPECT_EQ(loadedImageLibrary(), nullptr) << "writing a colour TIFF loaded the image module";

  const ReadBack r = readWithOpenImageIO(file("window.tif"));
  EXPECT_EQ(r.spec.width, 7);
  EXPECT_EQ(r.spec.height, 5);
  EXPECT_EQ(r.spec.x, 3);
  EXPECT_EQ(r.spec.y, 2);
  EXPECT_EQ(r.spec.full_width, 20);
  EXPECT_EQ(r.spec.full_height, 10);
  EXPECT_EQ(r.spec.nchannels, 4);
  EXPECT_EQ(r.spec.alpha_channel, 3);
  EXPECT_EQ(r.spec.channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(r.spec.format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(r.spec.get_string_attribute("Software"), "ribfarm test");
  EXPECT_EQ(r.bytes, std::vector<unsigned char>(pixels.begin(), pixels.end()));
}

// What the image library itself writes for the same picture is what libtiff alone writes:
// the same layout, compression and pixels when OpenImageIO reads either back.
template <typename T>
void expectSameAsTheImageLibrarys(const std::string& dir, int channels, PixelType type, double scale) {
  const ImageLayout layout = windowLayout(channels);
  const auto pixels = ramp<T>(layout, scale);
  const std::string ours = dir + "/ours.tif", library = dir + "/library.tif";
  ASSERT_EQ(writeTiff(ours, layout, kAttributes, type, pixels.data()).error, "");
  ASSERT_EQ(imageLibrary().write(library, library, layout, kAttributes, type, pixels.data()).error, "");
  const ReadBack a = readWithOpenImageIO(ours), b = readWithOpenImageIO(library);
  EXPECT_EQ(a.spec.x, b.spec.x);
  EXPECT_EQ(a.spec.y, b.spec.y);
  EXPECT_EQ(a.spec.full_width, b.spec.full_width);
  EXPECT_EQ(a.spec.full_height, b.spec.full_height);
  EXPECT_EQ(a.spec.nchannels, b.spec.nchannels);
  EXPECT_EQ(a.spec.alpha_channel, b.spec.alpha_channel);
  EXPECT_EQ(a.spec.channelnames, b.spec.channelnames);
  EXPECT_EQ(a.spec.format, b.spec.format);
  EXPECT_EQ(a.spec.get_string_attribute("compression"), b.spec.get_string_attribute("compression"));
  EXPECT_EQ(a.bytes, b.bytes);
}

TEST_F(TiffWriterTest, WritesWhatTheImageLibraryWritesForEachPixelType) {
  expectSameAsTheImageLibrarys<uint8_t>(dir_.string(), 4, PixelType::UInt8, 256);
  expectSameAsTheImageLibrarys<uint16_t>(dir_.string(), 4, PixelType::UInt16, 65536);
  expectSameAsTheImageLibrarys<float>(dir_.string(), 4, PixelType::Float, 3.75);
  expectSameAsTheImageLibrarys<uint8_t>(dir_.string(), 3, PixelType::UInt8, 256);
  expectSameAsTheImageLibrarys<float>(dir_.string(), 3, PixelType::Float, 1.0);
}

TEST_F(TiffWriterTest, AWholeFrameHasNoWindowTags) {
  ImageLayout layout = windowLayout(4);
  layout.x = layout.y = 0;
  layout.fullWidth = layout.fullHeight = 0;
  const auto pixels = ramp<uint8_t>(layout, 256);
  ASSERT_EQ(writeTiff(file("whole.tif"), layout, {}, PixelType::UInt8, pixels.data()).error, "");
  const ReadBack r = readWithOpenImageIO(file("whole.tif"));
  EXPECT_EQ(r.spec.x, 0);
  EXPECT_EQ(r.spec.y, 0);
  EXPECT_EQ(r.spec.full_width, 7);
  EXPECT_EQ(r.spec.full_height, 5);
  EXPECT_EQ(r.spec.find_attribute("XPosition"), nullptr);
}

TEST(TiffWriterChoice, TakesColourTiffsAndLeavesTheRestToTheImageLibrary) {
  EXPECT_TRUE(namesTiff("frame.tif"));
  EXPECT_TRUE(namesTiff("out/Frame.TIFF"));
  EXPECT_TRUE(namesTiff("tiff"));
  EXPECT_FALSE(namesTiff("frame.png"));
  EXPECT_FALSE(namesTiff("openexr"));
  EXPECT_FALSE(namesTiff("x.tif.exr"));

  EXPECT_TRUE(tiffWriterTakes(windowLayout(4), kAttributes));
  EXPECT_TRUE(tiffWriterTakes(windowLayout(3), {}));
  ImageLayout depth = windowLayout(4);
  depth.channels = 5;
  depth.channelNames.push_back("Z");
  depth.zChannel = 4;
  EXPECT_FALSE(tiffWriterTakes(depth, {}));
  ImageLayout alphaAlone;
  alphaAlone.width = alphaAlone.height = 4;
  alphaAlone.channels = 1;
  alphaAlone.channelNames = {"A"};
  alphaAlone.alphaChannel = 0;
  EXPECT_FALSE(tiffWriterTakes(alphaAlone, {}));
  EXPECT_FALSE(tiffWriterTakes(windowLayout(4), {{"worldtocamera", Matrix44{}}}));
}

TEST_F(TiffWriterTest, AMissingFolderIsAFileThatCannotBeOpened) {
  const ImageLayout layout = windowLayout(3);
  const auto pixels = ramp<uint8_t>(layout, 256);
  const WriteResult result = writeTiff(file("no/such/folder/x.tif"), layout, {}, PixelType::UInt8, pixels.data());
  EXPECT_FALSE(result.opened);
  EXPECT_NE(result.error.find("No such file or directory"), std::string::npos) << result.error;
}

TEST_F(TiffWriterTest, AFullDiskSaysSo) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  ImageLayout layout = windowLayout(4);
  layout.width = layout.height = 512;  // more than libtiff buffers before it writes
  layout.fullWidth = layout.fullHeight = 0;
  layout.x = layout.y = 0;
  const auto pixels = ramp<uint8_t>(layout, 256);
  // /dev/full refuses even the header, so the file counts as not opened; either way the
  // system's words are there, which the farm's storage pause looks for.
  const WriteResult result = writeTiff("/dev/full", layout, {}, PixelType::UInt8, pixels.data());
  EXPECT_NE(result.error.find("No space left on device"), std::string::npos) << result.error;
}

}  // namespace
}  // namespace ribfarm::imageio
