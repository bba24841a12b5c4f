#pragma once
// The irradiance cache on disk, for BMRT's Option "indirect" "seedfile"/"savefile" and
// Pixie's Attribute "irradiance" "handle" with "filemode" "r"/"w"/"rw": a frame's records
// (indirectdiffuse()'s, then occlusion()'s) in the order they were added, so a cache read
// back interpolates exactly as the one written did. The file is a header (magic, version,
// record counts) and the records' floats as one zstd frame with its checksum, so a truncated
// or damaged file is found out, never half read. Written to a temporary name beside the file
// and renamed over it: a reader sees the old file or the new, never part of one (the farm's
// bucket tasks of a frame write the same records, so which rename wins does not matter).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "renderer/shading/IrradianceCache.h"

namespace ribfarm::shading {

struct IrradianceFileRecords {
  std::vector<IrradianceRecord> irradiance, occlusion;
};

// nullopt, or what went wrong, naming the file.
std::optional<std::string> writeIrradianceFile(const std::filesystem::path& path, const IrradianceCache& irradiance,
                                               const IrradianceCache& occlusion);
// The records, or what is wrong with the file (missing, not a cache, another version,
// truncated, damaged, a record that is not finite), naming it; nothing is half read.
std::optional<std::string> readIrradianceFile(const std::filesystem::path& path, IrradianceFileRecords& out);

}  // namespace ribfarm::shading
