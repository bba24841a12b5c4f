#include "renderer/rib/Signature.h"

#include <array>
#include <charconv>
#include <stdexcept>
#include <string>

namespace ribfarm::rib {
namespace {

SignatureForm parseForm(std::string_view text) {
  SignatureForm form;
  size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    Slot slot{SlotKind::Float};
    switch (text[i++]) {
      case 'f': slot.kind = SlotKind::Float; break;
      case 'i': slot.kind = SlotKind::Int; break;
      case 's': slot.kind = SlotKind::String; break;
      case 'h': slot.kind = SlotKind::Handle; break;
      case 'F': slot.kind = SlotKind::FloatArray; break;
      case 'I': slot.kind = SlotKind::IntArray; break;
      case 'S': slot.kind = SlotKind::StringArray; break;
      case 'B': slot.kind = SlotKind::Basis; break;
      case 'P': slot.kind = SlotKind::Params; break;
      default: throw std::logic_error("bad signature in Requests.ri: " + std::string(text));
    }
    size_t end = i;
    while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
    if (end > i) std::from_chars(text.data() + i, text.data() + end, slot.fixedCount);
    i = end;
    form.slots.push_back(slot);
  }
  return form;
}

Signature parseSignature(std::string_view text) {
  Signature sig;
  size_t start = 0;
  while (true) {
    size_t bar = text.find('|', start);
    sig.forms.push_back(parseForm(text.substr(start, bar == std::string_view::npos ? bar : bar - start)));
    if (bar == std::string_view::npos) break;
    start = bar + 1;
  }
  if (sig.forms.size() == 1) {
    sig.fixedArity = true;
    for (const Slot& s : sig.forms[0].slots) {
      bool fixed = s.kind == SlotKind::Float || s.kind == SlotKind::Int || s.kind == SlotKind::String ||
                   s.kind == SlotKind::Handle || s.kind == SlotKind::Basis || (s.kind == SlotKind::FloatArray && s.fixedCount > 0);
      if (!fixed) sig.fixedArity = false;
    }
  }
  return sig;
}

}  // namespace

const Signature& signatureOf(RequestId id) {
  static const auto table = [] {
    std::array<Signature, kRequestCount> t;
    for (int i = 0; i < kRequestCount; ++i) t[i] = parseSignature(requestSignature(RequestId(i)));
    return t;
  }();
  return table[size_t(id)];
}

}  // namespace ribfarm::rib
