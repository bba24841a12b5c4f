#pragma once
// Message sizes by type, checked on a message's bytes before it is parsed: a job submission
// may be as large as --max-rib-bytes allows, a worker's result as large as the window of the
// task it is for, anything else 1 MiB. The scan reads only field headers (and, for a result,
// its small fields: which lease it is for), so an oversized message costs no allocation.
#include <cstdint>
#include <optional>
#include <string_view>

#include "proto/ribfarm.pb.h"

namespace ribfarm::server {

constexpr uint64_t kSmallMessageBytes = uint64_t(1) << 20;
// A result's pixels on the wire: RGBA and depth as 32-bit floats.
constexpr uint64_t kResultBytesPerPixel = 20;

// The field number of an envelope's body (the last body field, as the parser would keep it);
// 0 with none; -1 when the bytes are not a protobuf message.
int envelopeBody(std::string_view bytes);
// The result an envelope carries, with only its fields of at most `maxField` bytes and never
// its tile: the task, lease and token it is for. nullopt when it has no result.
std::optional<ribfarm::v1::TaskResult> resultHead(std::string_view bytes, size_t maxField = 4096);
// The most bytes of a result for a window of `pixels`: its pixels (zstd may grow incompressible
// data by under 1/128), plus 1 MiB for the rest (diagnostics, times).
uint64_t resultBytesFor(uint64_t pixels);

}  // namespace ribfarm::server
