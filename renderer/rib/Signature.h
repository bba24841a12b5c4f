#pragma once
// The positional-argument shape of a request, parsed once from Requests.def.
#include <vector>

#include "RequestId.h"

namespace ribfarm::rib {

enum class SlotKind : uint8_t { Float, Int, String, Handle, FloatArray, IntArray, StringArray, Basis, Params };

struct Slot {
  SlotKind kind;
  int fixedCount = 0;  // FloatArray "F6" -> 6; 0 = any length
};

// One form of a request. Alternatives of a request share their leading slots (see
// Requests.def), so a reader can build arguments before it knows which form it has.
struct SignatureForm {
  std::vector<Slot> slots;
  bool hasParams() const { return !slots.empty() && slots.back().kind == SlotKind::Params; }
  size_t positionalCount() const { return hasParams() ? slots.size() - 1 : slots.size(); }
};

struct Signature {
  std::vector<SignatureForm> forms;
  // True when the request can be emitted as soon as its last argument arrives: a single
  // form with a fixed number of tokens and no parameter list.
  bool fixedArity = false;
};

const Signature& signatureOf(RequestId id);

}  // namespace ribfarm::rib
