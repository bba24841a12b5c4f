#pragma once
// The runtime's operations, each over every active point of a batch: moving and converting
// values, the language's operators, structured control flow and the light loops. Built-in
// functions are in BuiltinOperations.h. The code generator picks the variant for the types.
#include <string_view>

#include "renderer/slexec/Program.h"

namespace ribfarm::slexec {

// The operand shapes the operators distinguish: a float, a triple, a matrix.
enum class Shape { Float, Triple, Matrix };
Shape shapeOf(BasicType b);

namespace ops {

// dst = args[0], the whole value (arrays too); a uniform value fills each active point.
Operation copy();
// A float as a triple (each component) or a matrix (the diagonal).
Operation floatToTriple();
Operation floatToMatrix();
// dst from args: 3 floats make a triple, 16 a matrix.
Operation construct();
// The operators of RSL over shapes l and r ('+', '-', '*', '/', '.', '^').
Operation arithmetic(char op, Shape l, Shape r);
Operation negate(Shape s);
// '<' '>' "<=" ">=" on floats; "==" "!=" on any shape (strings: `equalStrings`).
Operation compare(std::string_view op, Shape s);
Operation equalStrings(bool equal);
Operation logicalAnd();
Operation logicalOr();
Operation logicalNot();
// dst = args[0] != 0 ? args[1] : args[2]
Operation select();
// dst = args[0][args[1]]; and args[0][args[1]] = args[2] (dst unused). Indices are clamped.
Operation loadElement();
Operation storeElement();
// args[0] += constant (++, --).
Operation addConstant();
// A point, vector or normal written in the space named by string slot args[1] (aux: 0 point,
// 1 vector, 2 normal), carried to "current" space.
Operation fromSpace();
// A colour written in the colour space named by `text` ("hsv", ...), carried to RGB.
Operation colorFromSpace();

// Control flow: blocks[0] then, blocks[1] else, on args[0].
Operation ifElse();
// blocks[0] computes the condition into args[0] (none: forever), blocks[1] the body,
// blocks[2] the step.
Operation loop();
// aux: how many loops to leave (break n) or continue the n-th of (continue n).
Operation breakLoop();
Operation continueLoop();
// An inlined function's body, blocks[0], with its own frame for return.
Operation function();
Operation returnFunction();

// The light loops (LightLoops.cpp). illuminance: args are [category?] P [axis angle], aux 1
// when a category comes first; blocks[0] the body. illuminate: P [axis angle]; solar:
// axis angle.
Operation illuminance();
Operation illuminate();
Operation solar();

}  // namespace ops
}  // namespace ribfarm::slexec
