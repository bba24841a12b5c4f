#pragma once
// Reads preprocessed tokens into a SourceUnit: RISpec 3.2 chapters 11-14's grammar (shader
// and function definitions, declarations, statements, expressions), plus what BMRT, PRMan
// and Pixie shaders also write (gather, ++ and --, a ';' before a parameter list's ')').
// After a syntax error it skips to the next ';' or '}' and goes on, so one run reports every
// error.
#include <vector>

#include "renderer/slcomp/Ast.h"
#include "renderer/slcomp/CompileDiagnostics.h"
#include "renderer/slcomp/Token.h"

namespace ribfarm::slcomp {

struct ParserLimits {
  int maxNesting = 256;  // of expressions and statements: deeper input is refused, not recursed into
};

SourceUnit parse(const std::vector<Token>& tokens, Diagnostics& diagnostics, ParserLimits limits = {});

}  // namespace ribfarm::slcomp
