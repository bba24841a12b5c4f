#pragma once
// The runtime's side of the builtin table (slcomp/BuiltinSignatures.h): the operation for
// each typed signature. Arguments arrive as the signature lists them, converted to its
// types; a texture name comes as two slots, the string and its channel; optional parameter
// lists as name and value slots after the fixed arguments.
#include <string_view>
#include <vector>

#include "renderer/slcomp/BuiltinSignatures.h"
#include "renderer/slexec/Program.h"

namespace ribfarm::slexec {

// The operation for a signature, or nullptr when the runtime has none (the code generator
// then reports it at the call).
Operation builtinOperation(const slcomp::BuiltinSignature& signature);

// Registers the operations of one group of builtins (each BuiltinsX.cpp has one), by the
// signature's spelling ("float sin(float)").
struct BuiltinEntry {
  std::string_view spelled;
  Operation run;
};
std::vector<BuiltinEntry> mathBuiltins();
// The forms the table writes with "T", for one triple type ("color", "point" ...).
std::vector<BuiltinEntry> tripleMathBuiltins(const std::string& type);
std::vector<BuiltinEntry> geometryBuiltins();
std::vector<BuiltinEntry> colorAndStringBuiltins();
std::vector<BuiltinEntry> shadingBuiltins();
std::vector<BuiltinEntry> derivativeBuiltins();
std::vector<BuiltinEntry> atmosphereBuiltins();

// The step of a derivative where the surface gives none (du or dv of 0).
inline constexpr float kDerivativeStep = 1e-3f;

}  // namespace ribfarm::slexec
