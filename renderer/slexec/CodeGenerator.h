#pragma once
// From a checked shader (slcomp) to a Program for the batched runtime: a slot per variable
// and temporary, conversions made explicit, user functions inlined, and control flow as
// structured blocks. Reports what the runtime cannot run (at the call or statement) through
// the compilation's diagnostics.
#include <memory>

#include "renderer/slcomp/Compiler.h"
#include "renderer/slexec/Program.h"

namespace ribfarm::slexec {

// The program of the compilation's shader, or nullptr after errors in `c.diagnostics`.
std::unique_ptr<Program> generate(slcomp::Compilation& c, const slcomp::ShaderDefinition& shader);

}  // namespace ribfarm::slexec
