#pragma once
// The syntax tree of a shading-language file, as the parser builds it and the checker
// annotates it (the `type`, `varying` and binding fields, filled by Checker.h).
#include <memory>
#include <string>
#include <vector>

#include "renderer/slcomp/SourceLocation.h"
#include "renderer/slcomp/Type.h"

namespace ribfarm::slcomp {

struct Symbol;
struct BuiltinSignature;
struct FunctionDefinition;

struct Expression {
  enum class Kind {
    Number,       // number
    String,       // text
    Variable,     // text: the name
    Index,        // operands: array (or a texture name: channel), index
    Call,         // text: the function; operands: the arguments
    Tuple,        // (a, b, c) or the 16 numbers of a matrix: operands
    Cast,         // castType, optional space (text), operands[0]
    Unary,        // text: "-", "!", "++", "--" (prefix), "post++", "post--"
    Binary,       // text: the operator; operands: left, right
    Assign,       // text: "=", "+=", "-=", "*=", "/="; operands: target, value
    Conditional,  // operands: condition, if true, if false
  };
  Kind kind;
  SourceLocation where;
  std::string text;
  double number = 0;
  BasicType castType = BasicType::Void;
  bool hasSpace = false;  // a Cast with a space or colour-space name ("point "world" ...")
  std::vector<std::unique_ptr<Expression>> operands;

  // Filled by the checker.
  Type type;
  bool varying = false;
  const Symbol* symbol = nullptr;                 // Variable: what it names
  const BuiltinSignature* builtin = nullptr;      // Call: the builtin chosen
  const FunctionDefinition* function = nullptr;   // Call: the user function chosen
};
using ExpressionPtr = std::unique_ptr<Expression>;

struct VariableDeclaration {
  std::string name;
  SourceLocation where;
  Type type;
  Storage storage = Storage::Unmarked;
  bool output = false;
  bool isExtern = false;
  ExpressionPtr initializer;  // also a shader parameter's default
  const Symbol* symbol = nullptr;
};

struct Statement;
using StatementPtr = std::unique_ptr<Statement>;

struct FunctionDefinition {
  std::string name;
  SourceLocation where;
  Type result;  // void for none
  std::vector<VariableDeclaration> parameters;
  std::vector<StatementPtr> body;
  bool readsVarying = false;  // checker: it reads varying globals or extern variables
};

struct Statement {
  enum class Kind {
    Block,        // body
    Expression,   // expression
    Declaration,  // declarations
    If,           // expression; body[0] then, body[1] else (optional)
    While,        // expression; body[0]
    For,          // init, expression (condition), step; body[0]
    Break,        // level
    Continue,     // level
    Return,       // expression (optional)
    Illuminance,  // arguments; body[0]
    Illuminate,   // arguments; body[0]
    Solar,        // arguments; body[0]
    Gather,       // arguments; body[0], body[1] else (optional)
    Function,     // function (nested)
  };
  Kind kind;
  SourceLocation where;
  ExpressionPtr expression, init, step;
  std::vector<ExpressionPtr> arguments;
  std::vector<StatementPtr> body;
  std::vector<VariableDeclaration> declarations;
  std::unique_ptr<FunctionDefinition> function;
  int level = 1;
};

enum class ShaderType { Surface, Displacement, Light, Volume, Imager, Transformation };
std::string_view shaderTypeName(ShaderType t);

struct ShaderDefinition {
  ShaderType type;
  std::string name;
  SourceLocation where;
  std::vector<VariableDeclaration> parameters;
  std::vector<StatementPtr> body;
};

struct SourceUnit {
  std::vector<std::unique_ptr<FunctionDefinition>> functions;
  std::vector<ShaderDefinition> shaders;
};

}  // namespace ribfarm::slcomp
