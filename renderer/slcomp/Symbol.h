#pragma once
// What a name in a shader stands for once checked: a global variable (P, Ci ...), a shader's
// or function's parameter, or a local variable, with its type and whether its value may
// differ between shading points (varying) or is one value for the whole batch (uniform).
#include <deque>
#include <string>

#include "renderer/slcomp/SourceLocation.h"
#include "renderer/slcomp/Type.h"

namespace ribfarm::slcomp {

struct Symbol {
  enum class Kind { Global, ShaderParameter, FunctionParameter, Local };
  Kind kind;
  std::string name;
  Type type;
  bool varying = true;
  bool output = false;
  bool writable = true;
  SourceLocation where;
  int id = 0;  // numbers the symbols of one compilation, in declaration order
};

using SymbolTable = std::deque<Symbol>;

}  // namespace ribfarm::slcomp
