#pragma once
// How many values a primitive's variables of each storage class must have (RISpec 3.2,
// section 5 and the table of each primitive).
#include <optional>
#include <string>

#include "renderer/rib/Request.h"

namespace ribfarm::rib {

struct PrimitiveCounts {
  size_t uniform = 1;
  size_t varying = 1;
  size_t vertex = 1;
  size_t faceVarying = 1;

  size_t of(StorageClass c) const;
};

// The steps of the current Basis, which decide how a bicubic PatchMesh or Curves is cut.
struct BasisSteps {
  int u = 3;  // bezier
  int v = 3;
};

// Counts for a primitive request. `vertexCount` is the number of vertices of a Polygon or
// Points when the caller already knows it (the C API); otherwise it is taken from "P", "Pw"
// or "Pz". Returns nullopt, with the reason in `why`, when the positional arguments are
// inconsistent (a negative index, a patch mesh too small for its basis).
std::optional<PrimitiveCounts> primitiveCounts(const Request& r, BasisSteps steps, std::string* why,
                                               std::optional<size_t> vertexCount = std::nullopt);

// Values a variable must have: elements of its class times components per element.
size_t expectedValueCount(const Declaration& d, const PrimitiveCounts& counts, int colorComponents);

}  // namespace ribfarm::rib
