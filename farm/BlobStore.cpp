#include "farm/BlobStore.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "farm/BlobHash.h"
#include "farm/StorageFault.h"

namespace ribfarm::farm {
namespace fs = std::filesystem;

namespace {

std::optional<std::string> rawFromHex(const std::string& hex) {
  if (hex.size() != kBlobHashBytes * 2) return std::nullopt;
  std::string raw;
  for (size_t i = 0; i < hex.size(); i += 2) {
    auto digit = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1; };
    int hi = digit(hex[i]), lo = digit(hex[i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    raw.push_back(char(hi * 16 + lo));
  }
  return raw;
}

}  // namespace

BlobStore::BlobStore(std::string dir, uint64_t maxBytes) : dir_(std::move(dir)), maxBytes_(maxBytes) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (!fs::is_directory(dir_)) throw std::runtime_error(dir_ + ": cannot create the blob directory");
  // Blobs left by an earlier run, oldest first, so the least recently written go first.
  std::vector<std::pair<fs::file_time_type, std::pair<std::string, uint64_t>>> found;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    auto raw = rawFromHex(e.path().filename().string());
    if (!raw || !e.is_regular_file()) continue;
    found.push_back({e.last_write_time(ec), {*raw, e.file_size(ec)}});
  }
  std::sort(found.begin(), found.end());
  for (const auto& [time, blob] : found) {
    entries_[blob.first] = {blob.second, ++clock_};
    bytes_ += blob.second;
  }
}

std::string BlobStore::pathOf(const std::string& hash) const { return dir_ + "/" + hexOf(hash); }

void BlobStore::store(const std::string& hash, std::string_view data) {
  if (has(hash)) {
    touch(hash);
    return;
  }
  if (!writeFileAtomically(pathOf(hash), data))
    throw StorageFault(pathOf(hash) + ": cannot write blob: " + std::strerror(errno ? errno : EIO));
  entries_[hash] = {data.size(), ++clock_};
  bytes_ += data.size();
  evict(hash);
}

std::string BlobStore::put(std::string_view data) {
  std::string hash = blobHash(data);
  store(hash, data);
  return hash;
}

bool BlobStore::putVerified(const std::string& hash, std::string_view data) {
  if (blobHash(data) != hash) return false;
  store(hash, data);
  return true;
}

std::optional<std::string> BlobStore::get(const std::string& hash) {
  if (!has(hash)) return std::nullopt;
  touch(hash);
  return readWholeFile(pathOf(hash));
}

void BlobStore::touch(const std::string& hash) {
  if (auto e = entries_.find(hash); e != entries_.end()) e->second.lastUse = ++clock_;
}

bool BlobStore::intact(const std::string& hash) {
  if (!has(hash)) return false;
  auto data = readWholeFile(pathOf(hash));
  if (data && blobHash(*data) == hash) return true;
  drop(hash);
  return false;
}

void BlobStore::drop(const std::string& hash) {
  auto entry = entries_.find(hash);
  if (entry == entries_.end()) return;
  std::error_code ec;
  fs::remove(pathOf(hash), ec);
  bytes_ -= entry->second.size;
  entries_.erase(entry);
}

void BlobStore::evict(const std::string& keep) {
  while (maxBytes_ != 0 && bytes_ > maxBytes_ && entries_.size() > 1) {
    auto oldest = entries_.end();
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->first != keep && (oldest == entries_.end() || it->second.lastUse < oldest->second.lastUse)) oldest = it;
    if (oldest == entries_.end()) return;
    drop(oldest->first);
  }
}

}  // namespace ribfarm::farm
