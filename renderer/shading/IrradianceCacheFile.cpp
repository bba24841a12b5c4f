#include "renderer/shading/IrradianceCacheFile.h"

#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace ribfarm::shading {
namespace {

static_assert(std::endian::native == std::endian::little, "the cache file's floats and counts are little-endian");

constexpr char kMagic[8] = {'R', 'F', 'I', 'R', 'R', 'A', 'D', '\n'};
constexpr uint32_t kVersion = 1;
// P, N, value, radius, then each channel's rotation and translation gradients.
constexpr uint32_t kFloatsPerRecord = 3 + 3 + 3 + 1 + 9 + 9;
constexpr size_t kHeaderBytes = sizeof(kMagic) + 4 + 4 + 8 + 8;
// A file claiming more records than this is not read (it would be gigabytes).
constexpr uint64_t kMostRecords = uint64_t{1} << 24;

void put(std::vector<float>& out, Vec3f v) { out.insert(out.end(), {v.x, v.y, v.z}); }

Vec3f take(const float*& in) {
  const Vec3f v{in[0], in[1], in[2]};
  in += 3;
  return v;
}

void putRecords(std::vector<float>& out, const IrradianceCache& cache) {
  for (const IrradianceRecord& r : cache.records()) {
    put(out, r.P);
    put(out, r.N);
    put(out, r.value);
    out.push_back(r.radius);
    for (const Vec3f& g : r.gradients.rotation) put(out, g);
    for (const Vec3f& g : r.gradients.translation) put(out, g);
  }
}

IrradianceRecord takeRecord(const float*& in) {
  IrradianceRecord r;
  r.P = take(in);
  r.N = take(in);
  r.value = take(in);
  r.radius = *in++;
  for (Vec3f& g : r.gradients.rotation) g = take(in);
  for (Vec3f& g : r.gradients.translation) g = take(in);
  return r;
}

// What a gather makes: finite, with a unit normal and a positive radius.
bool usable(const IrradianceRecord& r) {
  bool ok = finite(r.P) && finite(r.N) && finite(r.value) && std::isfinite(r.radius) && r.radius > 0 &&
            std::abs(core::length(r.N) - 1) < 1e-3f;
  for (size_t c = 0; c < 3; ++c) ok = ok && finite(r.gradients.rotation[c]) && finite(r.gradients.translation[c]);
  return ok;
}

template <class T>
void putBytes(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <class T>
T takeBytes(const char*& in) {
  T v;
  std::memcpy(&v, in, sizeof(T));
  in += sizeof(T);
  return v;
}

std::string named(const std::filesystem::path& path, const std::string& what) {
  return "irradiance cache file \"" + path.string() + "\": " + what;
}

}  // namespace

std::optional<std::string> writeIrradianceFile(const std::filesystem::path& path, const IrradianceCache& irradiance,
                                               const IrradianceCache& occlusion) {
  std::vector<float> floats;
  floats.reserve((irradiance.size() + occlusion.size()) * kFloatsPerRecord);
  putRecords(floats, irradiance);
  putRecords(floats, occlusion);
  const size_t bytes = floats.size() * sizeof(float);
  std::string file;
  file.append(kMagic, sizeof(kMagic));
  putBytes(file, kVersion);
  putBytes(file, kFloatsPerRecord);
  putBytes(file, uint64_t(irradiance.size()));
  putBytes(file, uint64_t(occlusion.size()));
  ZSTD_CCtx* z = ZSTD_createCCtx();
  if (!z) return named(path, "out of memory compressing it");
  ZSTD_CCtx_setParameter(z, ZSTD_c_compressionLevel, 3);
  ZSTD_CCtx_setParameter(z, ZSTD_c_checksumFlag, 1);
  std::string frame(ZSTD_compressBound(bytes), '\0');
  const size_t n = ZSTD_compress2(z, frame.data(), frame.size(), floats.data(), bytes);
  ZSTD_freeCCtx(z);
  if (ZSTD_isError(n)) return named(path, std::string("compressing: ") + ZSTD_getErrorName(n));
  file.append(frame.data(), n);

  // A name of this process and call alone, so concurrent writers never share a temporary.
  static std::atomic<uint64_t> writes{0};
  std::filesystem::path temporary = path;
  temporary += ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(writes++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(file.data(), std::streamsize(file.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      return named(path, "could not be written");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return named(path, "could not be written: " + ec.message());
  }
  return std::nullopt;
}

std::optional<std::string> readIrradianceFile(const std::filesystem::path& path, IrradianceFileRecords& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return named(path, "cannot be opened");
  const std::string file{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) return named(path, "cannot be read");
  if (std::memcmp(file.data(), kMagic, std::min(file.size(), sizeof(kMagic))) != 0) return named(path, "not an irradiance cache");
  if (file.size() < kHeaderBytes) return named(path, "truncated (" + std::to_string(file.size()) + " bytes, shorter than its header)");
  const char* at = file.data() + sizeof(kMagic);
  const auto version = takeBytes<uint32_t>(at), perRecord = takeBytes<uint32_t>(at);
  const auto irradiance = takeBytes<uint64_t>(at), occlusion = takeBytes<uint64_t>(at);
  if (version != kVersion) return named(path, "version " + std::to_string(version) + ", this renderer reads " + std::to_string(kVersion));
  if (perRecord != kFloatsPerRecord) return named(path, "records of " + std::to_string(perRecord) + " floats, not " + std::to_string(kFloatsPerRecord));
  if (irradiance > kMostRecords || occlusion > kMostRecords)
    return named(path, "claims " + std::to_string(irradiance) + " + " + std::to_string(occlusion) + " records, more than " +
                           std::to_string(kMostRecords));
  const size_t bytes = size_t(irradiance + occlusion) * kFloatsPerRecord * sizeof(float);
  const char* frame = file.data() + kHeaderBytes;
  const size_t frameBytes = file.size() - kHeaderBytes;
  if (ZSTD_getFrameContentSize(frame, frameBytes) != bytes || ZSTD_findFrameCompressedSize(frame, frameBytes) != frameBytes)
    return named(path, "truncated or damaged (its records are not all there)");
  std::vector<float> floats(bytes / sizeof(float));
  const size_t n = ZSTD_decompress(floats.data(), bytes, frame, frameBytes);
  if (ZSTD_isError(n) || n != bytes) return named(path, std::string("damaged: ") + (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "short"));
  IrradianceFileRecords records;
  const float* f = floats.data();
  for (uint64_t i = 0; i < irradiance + occlusion; ++i) {
    const IrradianceRecord r = takeRecord(f);
    if (!usable(r)) return named(path, "record " + std::to_string(i) + " is not a valid record");
    (i < irradiance ? records.irradiance : records.occlusion).push_back(r);
  }
  out = std::move(records);
  return std::nullopt;
}

}  // namespace ribfarm::shading
