#pragma once
// Types of parameter-list variables: "uniform float Kd", "vertex point P", "facevarying float[2] st".
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace ribfarm::rib {

enum class StorageClass : uint8_t { Constant, Uniform, Varying, Vertex, FaceVarying, FaceVertex };
enum class ValueType : uint8_t { Float, Integer, String, Point, Vector, Normal, Color, HPoint, Matrix };

// What a variable's values are stored as.
enum class Storage : uint8_t { Floats, Ints, Strings };

struct Declaration {
  StorageClass storageClass = StorageClass::Uniform;
  ValueType type = ValueType::Float;
  int arraySize = 1;  // "float[2]" -> 2
  // Number of stored values per element; color uses the current ColorSamples count.
  int componentsPerElement(int colorComponents = 3) const;
  Storage storage() const;
  bool operator==(const Declaration&) const = default;
};

std::string_view storageClassName(StorageClass c);
std::string_view valueTypeName(ValueType t);
// "point", "float[2]": the type without its class.
std::string typeText(const Declaration& d);
// "vertex point" (no name): the text Declare takes as its second argument.
std::string declarationText(const Declaration& d);

// A parsed parameter token: the declaration (inline, declared or predeclared) and its name.
struct ParsedToken {
  Declaration decl;
  std::string_view name;
  bool inlineDeclared = false;
};

// Parses a Declare type string ("varying color", "float[3]", "string"); nullopt if malformed.
std::optional<Declaration> parseDeclaration(std::string_view text);

// The declarations in force: the predeclared standard tokens plus every Declare seen.
class DeclarationTable {
 public:
  DeclarationTable();
  // Returns false when the type text is malformed.
  bool declare(std::string_view name, std::string_view typeText);
  // Resolves a parameter token: an inline declaration ("uniform float Kd"), a declared or
  // predeclared name, or nullopt when the name is unknown or the inline form is malformed.
  std::optional<ParsedToken> resolve(std::string_view token) const;
  const Declaration* find(std::string_view name) const;

 private:
  struct Hash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, Declaration, Hash, std::equal_to<>> decls_;
};

}  // namespace ribfarm::rib
