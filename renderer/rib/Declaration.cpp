#include "renderer/rib/Declaration.h"

#include <array>
#include <charconv>
#include <utility>

namespace ribfarm::rib {
namespace {

constexpr std::array<std::pair<std::string_view, StorageClass>, 6> kClasses = {{
    {"constant", StorageClass::Constant},
    {"uniform", StorageClass::Uniform},
    {"varying", StorageClass::Varying},
    {"vertex", StorageClass::Vertex},
    {"facevarying", StorageClass::FaceVarying},
    {"facevertex", StorageClass::FaceVertex},
}};

constexpr std::array<std::pair<std::string_view, ValueType>, 10> kTypes = {{
    {"float", ValueType::Float},
    {"integer", ValueType::Integer},
    {"int", ValueType::Integer},
    {"string", ValueType::String},
    {"point", ValueType::Point},
    {"vector", ValueType::Vector},
    {"normal", ValueType::Normal},
    {"color", ValueType::Color},
    {"hpoint", ValueType::HPoint},
    {"matrix", ValueType::Matrix},
}};

// The standard tokens of RISpec 3.2 (section 3 tables) and the common renderer options and
// attributes that real files use without declaring them.
constexpr std::pair<std::string_view, std::string_view> kPredeclared[] = {
    {"P", "vertex point"},
    {"Pw", "vertex hpoint"},
    {"Pz", "vertex float"},
    {"N", "varying normal"},
    {"Np", "uniform normal"},
    {"Cs", "varying color"},
    {"Os", "varying color"},
    {"s", "varying float"},
    {"t", "varying float"},
    {"st", "varying float[2]"},
    {"width", "varying float"},
    {"constantwidth", "constant float"},
    {"Pref", "vertex point"},
    {"fov", "float"},
    {"Ka", "float"},
    {"Kd", "float"},
    {"Ks", "float"},
    {"Kr", "float"},
    {"roughness", "float"},
    {"specularcolor", "color"},
    {"texturename", "string"},
    {"amplitude", "float"},
    {"intensity", "float"},
    {"lightcolor", "color"},
    {"from", "point"},
    {"to", "point"},
    {"coneangle", "float"},
    {"conedeltaangle", "float"},
    {"beamdistribution", "float"},
    {"mindistance", "float"},
    {"maxdistance", "float"},
    {"distance", "float"},
    {"background", "color"},
    {"minsamples", "integer"},
    {"maxsamples", "integer"},
    {"origin", "integer[2]"},
    {"name", "string"},
    {"shadinggroup", "string"},
    {"shader", "string"},
    {"texture", "string"},
    {"archive", "string"},
    {"procedural", "string"},
    {"display", "string"},
    {"resource", "string"},
    {"bucketsize", "integer[2]"},
    {"gridsize", "integer"},
    {"texturememory", "integer"},
    {"eyesplits", "integer"},
    {"maxdepth", "integer"},
    {"bias", "float"},
    {"casts", "string"},
    {"shadows", "string"},
    {"casts_shadows", "string"},
    {"areaweight", "string"},
    {"max_raylevel", "integer"},
    {"nsamples", "integer"},
    {"maxerror", "float"},
    {"maxpixeldist", "float"},
    {"gradients", "integer"},
    {"maxdiffusedepth", "integer"},
    {"maxspeculardepth", "integer"},
    {"handle", "string"},
    {"filemode", "string"},
    {"savefile", "string"},
    {"seedfile", "string"},
    {"steps", "integer"},
    {"minpatchsamples", "integer"},
    {"averagecolor", "color"},
    {"emissioncolor", "color"},
    {"patchsize", "float"},
    {"elemsize", "float"},
    {"minsize", "float"},
    {"zonal", "string"},
    {"sphere", "float"},
    {"coordinatesystem", "string"},
    {"bumponly", "integer"},
    {"jitter", "integer"},
    {"depthfilter", "string"},
    {"samples", "integer"},
    {"compression", "string"},
    {"format", "string"},
    {"quantize", "float[4]"},
    {"dither", "float"},
    {"operation", "string"},
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string_view nextWord(std::string_view& s) {
  s = trim(s);
  size_t n = 0;
  while (n < s.size() && s[n] != ' ' && s[n] != '\t') ++n;
  std::string_view w = s.substr(0, n);
  s.remove_prefix(n);
  return w;
}

// Parses "class type[n]" with every part optional except the type. Stops before the name, if
// any, and leaves it in `rest`.
std::optional<Declaration> parseTypePrefix(std::string_view text, std::string_view& rest) {
  Declaration d;
  std::string_view s = text;
  std::string_view w = nextWord(s);
  for (const auto& [name, cls] : kClasses) {
    if (w == name) {
      d.storageClass = cls;
      w = nextWord(s);
      break;
    }
  }
  std::string_view typeWord = w;
  std::string_view arrayPart;
  if (auto br = w.find('['); br != std::string_view::npos) {
    typeWord = w.substr(0, br);
    arrayPart = w.substr(br);
  } else if (!trim(s).empty() && trim(s).front() == '[') {  // "float [2]"
    std::string_view t = trim(s);
    auto close = t.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    arrayPart = t.substr(0, close + 1);
    s = t.substr(close + 1);
  }
  bool found = false;
  for (const auto& [name, type] : kTypes) {
    if (typeWord == name) {
      d.type = type;
      found = true;
      break;
    }
  }
  if (!found) return std::nullopt;
  if (!arrayPart.empty()) {
    if (arrayPart.size() < 3 || arrayPart.back() != ']') return std::nullopt;
    std::string_view num = trim(arrayPart.substr(1, arrayPart.size() - 2));
    int n = 0;
    auto [p, ec] = std::from_chars(num.data(), num.data() + num.size(), n);
    if (ec != std::errc() || p != num.data() + num.size() || n < 1) return std::nullopt;
    d.arraySize = n;
  }
  rest = trim(s);
  return d;
}

}  // namespace

int Declaration::componentsPerElement(int colorComponents) const {
  int per = 1;
  switch (type) {
    case ValueType::Point:
    case ValueType::Vector:
    case ValueType::Normal: per = 3; break;
    case ValueType::Color: per = colorComponents; break;
    case ValueType::HPoint: per = 4; break;
    case ValueType::Matrix: per = 16; break;
    default: break;
  }
  return per * arraySize;
}

Storage Declaration::storage() const {
  if (type == ValueType::Integer) return Storage::Ints;
  if (type == ValueType::String) return Storage::Strings;
  return Storage::Floats;
}

std::string_view storageClassName(StorageClass c) { return kClasses[size_t(c)].first; }

std::string_view valueTypeName(ValueType t) {
  for (const auto& [name, type] : kTypes)
    if (type == t) return name;
  return "float";
}

std::string typeText(const Declaration& d) {
  std::string s(valueTypeName(d.type));
  if (d.arraySize != 1) {
    s += '[';
    s += std::to_string(d.arraySize);
    s += ']';
  }
  return s;
}

std::string declarationText(const Declaration& d) {
  std::string s(storageClassName(d.storageClass));
  s += ' ';
  s += typeText(d);
  return s;
}

std::optional<Declaration> parseDeclaration(std::string_view text) {
  std::string_view rest;
  auto d = parseTypePrefix(text, rest);
  if (!d || !rest.empty()) return std::nullopt;
  return d;
}

DeclarationTable::DeclarationTable() {
  for (const auto& [name, type] : kPredeclared) decls_.emplace(std::string(name), *parseDeclaration(type));
}

bool DeclarationTable::declare(std::string_view name, std::string_view typeText) {
  auto d = parseDeclaration(typeText);
  if (!d) return false;
  decls_.insert_or_assign(std::string(name), *d);
  return true;
}

const Declaration* DeclarationTable::find(std::string_view name) const {
  auto it = decls_.find(name);
  return it == decls_.end() ? nullptr : &it->second;
}

std::optional<ParsedToken> DeclarationTable::resolve(std::string_view token) const {
  if (token.find(' ') == std::string_view::npos && token.find('\t') == std::string_view::npos) {
    if (const Declaration* d = find(token)) return ParsedToken{*d, token, false};
    return std::nullopt;
  }
  std::string_view name;
  auto d = parseTypePrefix(token, name);
  if (!d || name.empty() || name.find_first_of(" \t") != std::string_view::npos) return std::nullopt;
  return ParsedToken{*d, name, true};
}

}  // namespace ribfarm::rib
