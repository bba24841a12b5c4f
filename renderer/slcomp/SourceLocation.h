#pragma once
// Where a piece of shading-language source came from: a file, a line and a column (1-based).
// Tokens that a macro produced carry the location of the macro's use, so a message points at
// the line the author wrote.
#include <string>
#include <string_view>

namespace ribfarm::slcomp {

struct SourceLocation {
  const std::string* file = nullptr;  // interned by the Preprocessor; lives as long as it
  int line = 0;
  int column = 0;

  // "FILE:LINE:COL"
  std::string format() const;
};

}  // namespace ribfarm::slcomp
