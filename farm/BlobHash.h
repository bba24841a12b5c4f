#pragma once
// Content addresses of the files a job ships: BLAKE2b-256 through libsodium. Equal bytes get
// the same address on every host, so a worker fetches a file only when it has not got it.
#include <optional>
#include <string>
#include <string_view>

namespace ribfarm::farm {

constexpr size_t kBlobHashBytes = 32;

// The raw 32-byte hash of `data`.
std::string blobHash(std::string_view data);
// Lower-case hex of a raw hash (file names in blob stores).
std::string hexOf(std::string_view raw);

// A whole file's contents; nullopt when it cannot be read.
std::optional<std::string> readWholeFile(const std::string& path);
// Writes `data` to `path` through a temporary file and a rename, so a reader (or a restart
// after a crash) sees either the old file or the whole new one.
bool writeFileAtomically(const std::string& path, std::string_view data);

}  // namespace ribfarm::farm
