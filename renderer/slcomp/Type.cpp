#include "renderer/slcomp/Type.h"

#include <array>

#include <fmt/format.h>

namespace ribfarm::slcomp {

namespace {
constexpr std::array<std::string_view, 8> kNames = {"void", "float", "color", "point", "vector", "normal", "matrix", "string"};
}

std::string_view basicTypeName(BasicType b) { return kNames[static_cast<size_t>(b)]; }

bool basicTypeFromKeyword(std::string_view word, BasicType& out) {
  for (size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == word) {
      out = static_cast<BasicType>(i);
      return true;
    }
  }
  return false;
}

std::string Type::name() const {
  if (arrayLength == 0) return std::string(basicTypeName(basic));
  if (arrayLength < 0) return fmt::format("{}[]", basicTypeName(basic));
  return fmt::format("{}[{}]", basicTypeName(basic), arrayLength);
}

}  // namespace ribfarm::slcomp
