#pragma once
// What a compiled shader shows the outside: its type, its name and its parameters with their
// types, storage classes and default values, as `ribslc --info` prints them (like sloinfo)
// and as the renderer types a RIB request's parameters by them.
#include <optional>
#include <string>
#include <vector>

#include "renderer/slcomp/Ast.h"

namespace ribfarm::slcomp {

struct ParameterInfo {
  std::string name;
  Type type;
  bool varying = false;
  bool output = false;
  // The default when it is a constant: floats (3 a triple, 16 a matrix, per element of an
  // array), or strings; `space` names the space or colour space a triple's default is
  // written in ("shader", "hsv"). Empty when the default is computed as the shader starts.
  std::vector<float> numbers;
  std::vector<std::string> strings;
  std::string space;
  bool constantDefault = false;
};

struct ShaderInterface {
  ShaderType type = ShaderType::Surface;
  std::string name;
  std::vector<ParameterInfo> parameters;
  const ParameterInfo* find(std::string_view name) const;
};

ShaderInterface describe(const ShaderDefinition& shader);
// sloinfo's layout: the shader, then each parameter with its type and default.
std::string formatInfo(const ShaderInterface& info);

}  // namespace ribfarm::slcomp
