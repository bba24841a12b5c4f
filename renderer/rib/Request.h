#pragma once
// One RIB request as the reader delivers it: positional arguments normalised to the request's
// signature (Requests.ri), then its parameter list.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "renderer/rib/Declaration.h"
#include "renderer/rib/RequestId.h"

namespace ribfarm::rib {

using FloatArray = std::vector<float>;
using IntArray = std::vector<int32_t>;
using StringArray = std::vector<std::string>;

// A positional argument. Scalars stay scalars; arrays are arrays whether they were written
// bracketed or as loose numbers.
using Arg = std::variant<float, int32_t, std::string, FloatArray, IntArray, StringArray>;

// Where a request came from: the file (or stream) name, line for ASCII, byte offset always.
struct SourceLocation {
  std::string file;
  int64_t line = 0;
  int64_t offset = 0;
};

// A structure comment that says where the lines after it come from, as C's #line does:
//   ##ribfarm-source 57 "shot.rib"
// means the next line is line 57 of shot.rib ("##ribfarm-source 80" alone: line 80 of the
// file named last). FrameSplitter writes them into the frames it cuts, so diagnostics from a
// worker's render of one frame name the submitted file's lines; the parser takes them for
// itself (its handler never sees them).
constexpr std::string_view kSourceMarker = "ribfarm-source ";
// The marker's text (without the leading "##") for line `line` of `file` (empty: the same
// file as the marker before).
std::string sourceMarker(const std::string& file, int64_t line);
// The place a marker's text names (file empty when it names none); nullopt when `text` is
// not one.
std::optional<SourceLocation> parseSourceMarker(std::string_view text);

struct Parameter {
  std::string token;  // as written: "Kd", "uniform float Kd"
  std::string name;   // the variable name: "Kd"
  Declaration decl;
  bool declared = true;  // false: the reader could not type it (undeclared name)
  std::variant<FloatArray, IntArray, StringArray> value;

  size_t size() const;
  const FloatArray* floats() const { return std::get_if<FloatArray>(&value); }
  const IntArray* ints() const { return std::get_if<IntArray>(&value); }
  const StringArray* strings() const { return std::get_if<StringArray>(&value); }
  bool operator==(const Parameter&) const = default;
};

using ParamList = std::vector<Parameter>;

struct Request {
  RequestId id = RequestId::version;
  std::vector<Arg> args;
  ParamList params;
  SourceLocation where;

  std::string_view name() const { return requestName(id); }

  // The positional arguments by name: r.arg<SphereArgs>().radius() (ArgumentViews.h, generated
  // from Requests.ri). The reader guarantees they match the signature.
  template <class View>
  View arg() const {
    return View{*this};
  }

  const Parameter* param(std::string_view name) const;

  // Same request, ignoring where it came from: what round-trip tests compare.
  bool sameAs(const Request& o) const { return id == o.id && args == o.args && params == o.params; }
};

}  // namespace ribfarm::rib
