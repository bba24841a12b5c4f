// The irradiance cache's file: what is written is read back bit for bit, in order; a missing,
// foreign, truncated or damaged file is an error naming it, and nothing of it is kept.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "renderer/shading/IrradianceCacheFile.h"

namespace ribfarm::shading {
namespace {

class IrradianceCacheFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("irradiance-file-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    for (int i = 0; i < 12; ++i) {
      IrradianceRecord r{{float(i), 0.5f * float(i), -1}, core::normalize(Vec3f{0.1f * float(i), 1, 0}),
                         {0.1f * float(i), 0.2f, 0.3f + float(i)}, 0.25f + float(i)};
      for (size_t c = 0; c < 3; ++c) {
        r.gradients.rotation[c] = {float(c), -0.5f, 0.125f * float(i)};
        r.gradients.translation[c] = {-float(i), 1e-7f, float(c) / 3};
      }
      (i % 3 == 0 ? occlusion_ : irradiance_).add(std::vector{r});
    }
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void put(const std::filesystem::path& p, const std::string& b) { std::ofstream(p, std::ios::binary) << b; }
  static bool same(std::span<const IrradianceRecord> a, std::span<const IrradianceRecord> b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
  }

  std::filesystem::path dir_;
  IrradianceCache irradiance_, occlusion_;
};

TEST_F(IrradianceCacheFile, WhatIsWrittenIsReadBackBitForBitInOrder) {
  const auto path = dir_ / "cache.irr";
  ASSERT_EQ(writeIrradianceFile(path, irradiance_, occlusion_), std::nullopt);
  IrradianceFileRecords read;
  ASSERT_EQ(readIrradianceFile(path, read), std::nullopt);
  EXPECT_EQ(read.irradiance.size(), 8u);
  EXPECT_EQ(read.occlusion.size(), 4u);
  EXPECT_TRUE(same(read.irradiance, irradiance_.records()));
  EXPECT_TRUE(same(read.occlusion, occlusion_.records()));
  // Written again over itself, by rename: no temporary is left beside it.
  ASSERT_EQ(writeIrradianceFile(path, occlusion_, IrradianceCache{}), std::nullopt);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()), 1);
  ASSERT_EQ(readIrradianceFile(path, read), std::nullopt);
  EXPECT_TRUE(same(read.irradiance, occlusion_.records()));
  EXPECT_TRUE(read.occlusion.empty());
}

TEST_F(IrradianceCacheFile, MissingForeignAndUnwritableFilesAreNamed) {
  IrradianceFileRecords read;
  const auto missing = dir_ / "missing.irr";
  auto error = readIrradianceFile(missing, read);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find(missing.string()), std::string::npos) << *error;
  EXPECT_NE(error->find("cannot be opened"), std::string::npos) << *error;
  put(dir_ / "image.tif", std::string("II*\0 a TIFF file, not a cache at all", 36));
  error = readIrradianceFile(dir_ / "image.tif", read);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("image.tif\": not an irradiance cache"), std::string::npos) << *error;
  error = writeIrradianceFile(dir_ / "no-such-dir" / "cache.irr", irradiance_, occlusion_);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("no-such-dir/cache.irr\": could not be written"), std::string::npos) << *error;
}

TEST_F(IrradianceCacheFile, AnotherVersionIsNamed) {
  const auto path = dir_ / "cache.irr";
  ASSERT_EQ(writeIrradianceFile(path, irradiance_, occlusion_), std::nullopt);
  std::string b = bytes(path);
  b[8] = 7;  // the version, after the magic
  put(path, b);
  IrradianceFileRecords read;
  const auto error = readIrradianceFile(path, read);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("version 7, this renderer reads 1"), std::string::npos) << *error;
}

// Every truncation and every byte flipped in turn: an error naming the file with nothing
// kept, or (a flip zstd's frame does not depend on) exactly the records written.
TEST_F(IrradianceCacheFile, TruncatedOrDamagedFilesAreErrorsNeverHalfRead) {
  const auto path = dir_ / "cache.irr", bad = dir_ / "bad.irr";
  ASSERT_EQ(writeIrradianceFile(path, irradiance_, occlusion_), std::nullopt);
  const std::string good = bytes(path);
  const IrradianceFileRecords untouched{{irradiance_.records()[0]}, {}};
  auto check = [&](const std::string& b, const std::string& what) {
    put(bad, b);
    IrradianceFileRecords read = untouched;
    const auto error = readIrradianceFile(bad, read);
    if (error) {
      EXPECT_NE(error->find(bad.string()), std::string::npos) << what << ": " << *error;
      EXPECT_TRUE(same(read.irradiance, untouched.irradiance) && read.occlusion.empty()) << what;
      return 1;
    }
    EXPECT_TRUE(same(read.irradiance, irradiance_.records()) && same(read.occlusion, occlusion_.records())) << what;
    return 0;
  };
  int errors = 0;
  for (size_t n = 0; n < good.size(); ++n) errors += check(good.substr(0, n), "first " + std::to_string(n) + " bytes");
  EXPECT_EQ(errors, int(good.size()));
  errors = 0;
  for (size_t i = 0; i < good.size(); ++i) {
    std::string b = good;
    b[i] = char(b[i] ^ 0x5a);
    errors += check(b, "byte " + std::to_string(i) + " flipped");
  }
  EXPECT_GT(errors, int(good.size()) * 9 / 10);
  EXPECT_EQ(check(good + "trailing", "bytes after the frame"), 1);
}

}  // namespace
}  // namespace ribfarm::shading
