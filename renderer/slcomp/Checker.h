#pragma once
// The semantic pass: names bound to symbols, every expression typed (RSL's conversions and
// its choice of overload by argument and expected type), uniform and varying decided, and the
// language's rules checked: what each shader type may read and write, lvalues for outputs,
// no varying value stored in a uniform variable, loops for break and continue. Warnings for
// parameters and variables never used and for variables read before they are set.
#include "renderer/slcomp/Ast.h"
#include "renderer/slcomp/CompileDiagnostics.h"
#include "renderer/slcomp/Symbol.h"

namespace ribfarm::slcomp {

void check(SourceUnit& unit, SymbolTable& symbols, Diagnostics& diagnostics);

}  // namespace ribfarm::slcomp
