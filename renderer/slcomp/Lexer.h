#pragma once
// Splits one source file into tokens: identifiers, numbers, strings and punctuators, with
// comments and backslash-newline line splices removed (RISpec 3.2 chapter 11 and the C
// preprocessor's phases 1-3).
#include <string_view>
#include <vector>

#include "renderer/slcomp/CompileDiagnostics.h"
#include "renderer/slcomp/Token.h"

namespace ribfarm::slcomp {

// The tokens of `text`, which came from `file`; the last is EndOfInput.
std::vector<Token> lex(std::string_view text, const std::string* file, Diagnostics& diagnostics);

}  // namespace ribfarm::slcomp
