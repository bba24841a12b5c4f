#include "renderer/slcomp/ShaderInterface.h"

#include <cmath>

#include <fmt/format.h>

namespace ribfarm::slcomp {
namespace {

// Folds a default that is written as a constant: numbers, strings, tuples, casts, unary minus
// and arithmetic on floats. False for anything computed (globals, calls, other parameters).
bool fold(const Expression& e, ParameterInfo& out, std::vector<float>& numbers) {
  using K = Expression::Kind;
  switch (e.kind) {
    case K::Number: numbers.push_back(static_cast<float>(e.number)); return true;
    case K::String: out.strings.push_back(e.text); return true;
    case K::Tuple: {
      for (const ExpressionPtr& v : e.operands) {
        std::vector<float> one;
        if (!fold(*v, out, one)) return false;
        numbers.insert(numbers.end(), one.begin(), one.end());
      }
      return true;
    }
    case K::Cast: {
      std::vector<float> inner;
      if (!fold(*e.operands[0], out, inner)) return false;
      size_t width = e.castType == BasicType::Matrix ? 16 : e.castType == BasicType::Float || e.castType == BasicType::String ? 1 : 3;
      if (inner.size() == 1 && width == 16) {  // a float makes a matrix of it times identity
        float d = inner[0];
        inner.assign(16, 0.f);
        inner[0] = inner[5] = inner[10] = inner[15] = d;
      } else if (inner.size() == 1 && width == 3) {
        inner.assign(3, inner[0]);
      }
      if (e.hasSpace) out.space = e.text;
      numbers.insert(numbers.end(), inner.begin(), inner.end());
      return true;
    }
    case K::Unary: {
      std::vector<float> inner;
      if (e.text != "-" || !fold(*e.operands[0], out, inner)) return false;
      for (float& v : inner) v = -v;
      numbers.insert(numbers.end(), inner.begin(), inner.end());
      return true;
    }
    case K::Binary: {
      std::vector<float> a, b;
      if (!fold(*e.operands[0], out, a) || !fold(*e.operands[1], out, b)) return false;
      if (a.size() != 1 || b.size() != 1) return false;
      const std::string& op = e.text;
      float v = op == "+" ? a[0] + b[0] : op == "-" ? a[0] - b[0] : op == "*" ? a[0] * b[0] : op == "/" && b[0] != 0 ? a[0] / b[0] : NAN;
      if (std::isnan(v)) return false;
      numbers.push_back(v);
      return true;
    }
    default: return false;
  }
}

}  // namespace

const ParameterInfo* ShaderInterface::find(std::string_view name) const {
  for (const ParameterInfo& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

ShaderInterface describe(const ShaderDefinition& shader) {
  ShaderInterface info;
  info.type = shader.type;
  info.name = shader.name;
  for (const VariableDeclaration& d : shader.parameters) {
    ParameterInfo p;
    p.name = d.name;
    p.type = d.type;
    p.varying = d.storage == Storage::Varying;
    p.output = d.output;
    if (d.initializer) {
      std::vector<float> numbers;
      ParameterInfo folded = p;
      if (fold(*d.initializer, folded, numbers)) {
        // A float default of a triple or a matrix is that float in each component (a matrix:
        // on the diagonal), as the assignment would make it.
        if (numbers.size() == 1 && d.type.isTriple()) numbers.assign(3, numbers[0]);
        if (numbers.size() == 1 && d.type.is(BasicType::Matrix)) {
          float v = numbers[0];
          numbers.assign(16, 0.f);
          numbers[0] = numbers[5] = numbers[10] = numbers[15] = v;
        }
        p = std::move(folded);
        p.numbers = std::move(numbers);
        p.constantDefault = true;
      }
    }
    info.parameters.push_back(std::move(p));
  }
  return info;
}

std::string formatInfo(const ShaderInterface& info) {
  std::string out = fmt::format("{} \"{}\"\n", shaderTypeName(info.type), info.name);
  for (const ParameterInfo& p : info.parameters) {
    out += fmt::format("    \"{}\" \"{}parameter {} {}\"\n", p.name, p.output ? "output " : "", p.varying ? "varying" : "uniform",
                       p.type.name());
    if (!p.constantDefault) {
      out += "\t\tDefault value: (computed when the shader starts)\n";
      continue;
    }
    std::string value;
    if (p.type.basic == BasicType::String) {
      for (const std::string& s : p.strings) value += fmt::format("{}\"{}\"", value.empty() ? "" : " ", s);
    } else {
      for (float v : p.numbers) value += fmt::format("{}{}", value.empty() ? "" : " ", v);
      if (p.numbers.size() > 1) value = "[" + value + "]";
      if (!p.space.empty()) value = fmt::format("\"{}\" {}", p.space, value);
    }
    out += fmt::format("\t\tDefault value: {}\n", value);
  }
  return out;
}

}  // namespace ribfarm::slcomp
