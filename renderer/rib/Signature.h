#pragma once
// The positional-argument shape of a request, parsed once from its signature (Requests.ri):
// one slot per positional argument, separated by spaces, alternative forms by '|'.
//   f  float            i  integer          s  string         h  handle (integer or string)
//   F  float array      Fn float array of exactly n elements (bracketed, or n loose numbers)
//   I  integer array    S  string array     B  basis (a string name or a 16-float matrix)
//   P  parameter list (always last)
// A slot may also be given as a one-element array ("Sphere [1] ..."), and F/I/Fn accept
// loose numbers ("Color 1 0 0"), as real exporters write both.
#include <vector>

#include "renderer/rib/RequestId.h"

namespace ribfarm::rib {

enum class SlotKind : uint8_t { Float, Int, String, Handle, FloatArray, IntArray, StringArray, Basis, Params };

struct Slot {
  SlotKind kind;
  int fixedCount = 0;  // FloatArray "F6" -> 6; 0 = any length
};

// One form of a request. Alternatives of a request share their leading slots (see
// Requests.ri), so a reader can build arguments before it knows which form it has.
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
