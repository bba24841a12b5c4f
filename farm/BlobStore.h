#pragma once
// A directory of content-addressed files, one per blob, named by the hex of its hash. The
// coordinator keeps every blob of its jobs in one; a worker keeps its cache in one with a
// size bound, dropping the least recently used blobs past it. What is on disk survives a
// restart; a blob is written through a temporary file, so a crash leaves no torn blob.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace ribfarm::farm {

class BlobStore {
 public:
  // maxBytes 0: no bound. Creates the directory; throws std::runtime_error when it cannot.
  explicit BlobStore(std::string dir, uint64_t maxBytes = 0);

  // Stores `data` (unless present) and returns its raw hash. This and putVerified throw
  // StorageFault when the blob cannot be written.
  std::string put(std::string_view data);
  // Stores data that should have hash `hash`; false, storing nothing, when it has not.
  bool putVerified(const std::string& hash, std::string_view data);
  std::optional<std::string> get(const std::string& hash);
  bool has(const std::string& hash) const { return entries_.count(hash) != 0; }
  // Stored and its file still hashes to `hash`. A blob whose file changed on disk (bit rot,
  // another tool, a write cut short) is dropped, so it is fetched again, never used.
  bool intact(const std::string& hash);
  // The file holding a blob (valid while it is stored).
  std::string pathOf(const std::string& hash) const;
  // Marks a blob used now, so eviction spares it the longest.
  void touch(const std::string& hash);
  // Removes a blob and its file (nothing when it is not stored).
  void erase(const std::string& hash) { drop(hash); }

  uint64_t bytes() const { return bytes_; }
  size_t count() const { return entries_.size(); }

 private:
  void store(const std::string& hash, std::string_view data);
  void evict(const std::string& keep);
  void drop(const std::string& hash);  // its file and its entry

  struct Entry {
    uint64_t size = 0;
    uint64_t lastUse = 0;
  };
  std::string dir_;
  uint64_t maxBytes_;
  uint64_t bytes_ = 0;
  uint64_t clock_ = 0;
  std::map<std::string, Entry> entries_;
};

}  // namespace ribfarm::farm
