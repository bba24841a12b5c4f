#pragma once
// The shading language's types (RISpec 3.2 section 11.1): float, the triples color, point,
// vector and normal, matrix and string, each uniform or varying, alone or as a fixed-size
// array; void only as a function's result.
#include <string>
#include <string_view>

namespace ribfarm::slcomp {

enum class BasicType : unsigned char { Void, Float, Color, Point, Vector, Normal, Matrix, String };

// The storage class as written; the checker decides what an unmarked one is.
enum class Storage : unsigned char { Unmarked, Uniform, Varying };

struct Type {
  BasicType basic = BasicType::Void;
  int arrayLength = 0;  // 0: not an array; -1: an array of any length (a function's parameter)

  bool isArray() const { return arrayLength != 0; }
  Type element() const { return {basic, 0}; }
  bool isTriple() const { return !isArray() && (basic == BasicType::Color || isSpatial()); }
  // point, vector and normal: positions and directions, converted into one another freely.
  bool isSpatial() const {
    return !isArray() && (basic == BasicType::Point || basic == BasicType::Vector || basic == BasicType::Normal);
  }
  bool is(BasicType b) const { return !isArray() && basic == b; }
  bool operator==(const Type&) const = default;

  std::string name() const;  // "float", "point[3]", "color[]"
};

std::string_view basicTypeName(BasicType b);
// The type a keyword names ("float" ... "string", "void"), or false.
bool basicTypeFromKeyword(std::string_view word, BasicType& out);

}  // namespace ribfarm::slcomp
